//! Blinn-Phong shading, term by term, so a lesson can show each one.

use glam::Vec3;

use crate::stages::Stages;

/// A point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Position, in the space the shading point is in.
    pub position: Vec3,
    /// Intensity I (per channel).
    pub intensity: Vec3,
}

/// Blinn-Phong material coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Ambient coefficient ka.
    pub ka: Vec3,
    /// Diffuse coefficient kd (the surface colour).
    pub kd: Vec3,
    /// Specular coefficient ks.
    pub ks: Vec3,
    /// Specular exponent p.
    pub p: f32,
}

/// The three terms of one light at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Terms {
    /// `ka·Ia`.
    pub ambient: Vec3,
    /// `kd·(I/r²)·max(0, n·l)`.
    pub diffuse: Vec3,
    /// `ks·(I/r²)·max(0, n·h)^p`.
    pub specular: Vec3,
}

impl Terms {
    /// ambient + diffuse + specular.
    pub fn sum(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }
}

/// The vectors of Blinn-Phong at a point: unit `l` (to the light), `v` (to the eye), `h`
/// (half vector), and `r²`, the squared distance to the light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingVectors {
    /// Unit vector to the light.
    pub l: Vec3,
    /// Unit vector to the eye.
    pub v: Vec3,
    /// Unit half vector between l and v.
    pub h: Vec3,
    /// Squared distance to the light.
    pub r2: f32,
}

/// l, v, h and r² at point `p` for a light at `light` and an eye at `eye`.
#[inline]
pub fn shading_vectors(p: Vec3, light: Vec3, eye: Vec3) -> ShadingVectors {
    let v = (eye - p).normalize();
    let to_light = light - p;
    let r2 = to_light.length_squared();
    let l = to_light / r2.sqrt();
    // (4.4) The half vector: halfway between the light and view directions.
    let h = (l + v).normalize();
    ShadingVectors { l, v, h, r2 }
}

/// The three Blinn-Phong terms of one light at point `p` with unit normal `n`, each from its
/// stage: (4.1) [`Stages::ambient`], (4.2) [`Stages::diffuse`], (4.3) [`Stages::specular`].
#[inline]
pub fn blinn_phong_terms<S: Stages + ?Sized>(
    stages: &S,
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    light: &Light,
    ambient_intensity: Vec3,
    m: &Material,
) -> Terms {
    Terms {
        ambient: stages.ambient(m.ka, ambient_intensity),
        diffuse: stages.diffuse(m.kd, light, p, n),
        specular: stages.specular(m.ks, m.p, light, p, n, eye),
    }
}

/// `x^p` for the specular lobe, x in [0, 1]. A whole exponent below 2¹⁶ (the course's is 150)
/// is raised by squaring in f64, good to about 10⁻¹⁵, so the f32 it rounds to is x^p correctly
/// rounded: as accurate as `powf` or more (for p = 150 they differ by one ulp on 21 549 of the
/// 1.07·10⁹ floats in [0, 1], where glibc's `powf` is the one off), and inline, not a call.
#[inline]
pub fn specular_power(x: f32, p: f32) -> f32 {
    // A whole p in range: it survives the round trip through u32 (which, unlike `fract`, needs
    // no call to the C library's `truncf` on x86-64).
    let e = p as u32;
    if !(0.0..65536.0).contains(&p) || e as f32 != p {
        return x.powf(p);
    }
    let (mut base, mut e, mut power) = (x as f64, e, 1.0f64);
    while e > 0 {
        if e & 1 == 1 {
            power *= base;
        }
        base *= base;
        e >>= 1;
    }
    power as f32
}

/// Blinn-Phong summed over `lights`, the ambient term counted once per light (as the course's
/// framework does).
// Always inlined: a shader passes constant lights and materials, and inlined, the repeated
// divisions and products of those constants fold away, and so do the vectors the diffuse and
// specular stages both compute.
#[inline(always)]
pub fn blinn_phong<S: Stages + ?Sized>(
    stages: &S,
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    lights: &[Light],
    ambient_intensity: Vec3,
    m: &Material,
) -> Vec3 {
    blinn_phong_seen(stages, (p, n, eye), lights, ambient_intensity, m, |_, _| {})
}

/// [`blinn_phong`] at `(p, n, eye)`, telling `seen` each light's terms (for `tutor trace`).
#[inline(always)]
pub fn blinn_phong_seen<S: Stages + ?Sized>(
    stages: &S,
    (p, n, eye): (Vec3, Vec3, Vec3),
    lights: &[Light],
    ambient_intensity: Vec3,
    m: &Material,
    mut seen: impl FnMut(&Light, &Terms),
) -> Vec3 {
    let mut sum = Vec3::ZERO;
    for light in lights {
        let terms = blinn_phong_terms(stages, p, n, eye, light, ambient_intensity, m);
        seen(light, &terms);
        sum += terms.sum();
    }
    sum
}
