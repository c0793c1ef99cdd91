//! The lesson's scene and per-pixel bump mapping: one rasterization pass records what each
//! visible pixel sees (view-space p, n, uv and the interpolated vertex tangent), and every
//! picture of the lesson is then computed from those samples with the shared code of
//! `src/tangent.rs`.

use crate::stages::Reference;
use crate::t;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};

use crate::framebuffer::Framebuffer;
use crate::games101::COURSE;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Matrices};
use crate::raster::{draw_capture, DrawStats, Fragment, PixelMap, RasterSettings};
use crate::tangent::{course_tbn, height_differences, orthonormal_frame, perturbed_normal, vertex_tangents};
use crate::texture::Texture;
use crate::transform::{rotate_x, rotate_y};
use crate::viewport::screen_from_ndc;

/// The model is turned about y by the course's 140° ...
pub const YAW_DEGREES: f32 = 140.0;
/// ... then tipped toward the eye about x, so that its top (the sphere's pole) is in view
/// and the view-space y is not the model's axis ...
pub const TILT_DEGREES: f32 = 25.0;
/// ... after being fitted (its bounding box's half-diagonal) into this radius around the
/// origin: for Spot about the course's size (scale 3.5 instead of 2.5), for the sphere a
/// radius of 2.6.
pub const MODEL_RADIUS: f32 = 4.5;
/// The default image size.
pub const DEFAULT_SIZE: (u32, u32) = (400, 400);

/// Which tangent frame the bumps are applied in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TangentFrame {
    /// (6.4) The course's frame, from the interpolated normal alone.
    Course,
    /// (6.6), (6.7) The frame from the uv layout, per vertex, interpolated and re-orthonormalized.
    UvDerivatives,
}

impl TangentFrame {
    /// A short name for captions.
    pub fn name(self) -> String {
        match self {
            TangentFrame::Course => t!("lesson6-scene-name-1"),
            TangentFrame::UvDerivatives => t!("lesson6-scene-name-2"),
        }
    }
}

/// What the rasterizer left at one visible pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The view-space position (the shading point).
    pub p_view: Vec3,
    /// The interpolated, re-normalized view-space normal.
    pub n: Vec3,
    /// The texture coordinates.
    pub uv: Vec2,
    /// The interpolated view-space vertex tangent (xyz) and its handedness (w).
    pub tangent: Vec4,
}

impl Sample {
    /// The tangent frame `[t b n]` of `frame` at this pixel.
    pub fn tbn(&self, frame: TangentFrame) -> Mat3 {
        match frame {
            TangentFrame::Course => course_tbn(self.n),
            TangentFrame::UvDerivatives => {
                let t = self.tangent.truncate();
                let handed = if self.tangent.w < 0.0 { -1.0 } else { 1.0 };
                orthonormal_frame(self.n, t, self.n.cross(t) * handed)
            }
        }
    }

    /// The course's (dU, dV) at this pixel's uv.
    pub fn slopes(&self, map: &Texture) -> (f32, f32) {
        height_differences(map, self.uv, COURSE.kh, COURSE.kn)
    }

    /// (6.3) The bumped normal in `frame`.
    pub fn bumped_normal(&self, map: &Texture, frame: TangentFrame) -> Vec3 {
        let (d_u, d_v) = self.slopes(map);
        perturbed_normal(self.tbn(frame), d_u, d_v)
    }
}

/// The visible samples of one render.
pub struct Samples {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The sample of every visible pixel.
    pub samples: PixelMap<Sample>,
    /// The projection, to put view-space points on the screen.
    pub clip_from_view: Mat4,
    /// The render's triangle and fragment counts.
    pub stats: DrawStats,
    /// Triangles whose uvs were degenerate when the vertex tangents were summed.
    pub skipped_uv_triangles: usize,
}

impl Samples {
    /// The sample at screen pixel (x, y), y up.
    pub fn at(&self, x: u32, y: u32) -> Option<&Sample> {
        self.samples.at(x, y)
    }

    /// Every visible pixel with its sample.
    pub fn iter(&self) -> impl Iterator<Item = (u32, u32, &Sample)> + '_ {
        self.samples.iter()
    }

    /// Number of visible pixels.
    pub fn covered(&self) -> usize {
        self.samples.len()
    }

    /// Where the view-space point `p_view` lands on the screen (x, y in pixels, y up), by the
    /// same projection, (1.7) divide and (1.6) viewport the rasterizer used.
    pub fn project(&self, p_view: Vec3) -> Option<Vec2> {
        let p_clip = self.clip_from_view * p_view.extend(1.0);
        if p_clip.w <= 0.0 {
            return None;
        }
        let p_ndc = p_clip.truncate() / p_clip.w;
        Some(screen_from_ndc(p_ndc, self.width, self.height).truncate())
    }

    /// An image of `colour(sample)` over the visible pixels, `background` elsewhere.
    pub fn image(&self, background: Vec3, colour: impl Fn(&Sample) -> Vec3) -> image::RgbImage {
        self.samples.to_image(background, colour)
    }
}

/// The lesson's matrices for an image of `size`: the model fitted, turned 140° about y and
/// tipped 25° toward the eye at (0, 0, 10), fov 45°.
pub fn matrices(mesh: &Mesh, size: (u32, u32)) -> Matrices {
    let camera = COURSE.camera();
    let aspect = size.0 as f32 / size.1 as f32;
    let world_from_model = rotate_x(TILT_DEGREES) * rotate_y(YAW_DEGREES) * fit_to_radius(mesh, MODEL_RADIUS);
    Matrices::new(world_from_model, &camera, aspect)
}

/// A model-space tangent in view space. Tangents lie along the surface, like differences of
/// points, so they go with the model-view matrix itself — not with the inverse transpose
/// that normals need; the two agree only for rotations and uniform scales.
pub fn tangent_to_view(view_from_model: Mat4, t: Vec3) -> Vec3 {
    (Mat3::from_mat4(view_from_model) * t).normalize_or_zero()
}

/// Rasterizes `mesh` (whose uvs are `uvs`) and keeps what every visible pixel sees.
pub fn rasterize(mesh: &Mesh, uvs: &[Vec2], size: (u32, u32)) -> Samples {
    let m = matrices(mesh, size);
    let tangents = vertex_tangents(mesh, uvs);
    let view_from_model = m.view_from_model();
    let mut vertices = vertex_stage(mesh, &m);
    for (v, t) in vertices.iter_mut().zip(&tangents.tangents) {
        v.varyings.attr = tangent_to_view(view_from_model, t.truncate()).extend(t.w);
    }
    let (width, height) = size;
    let mut fb = Framebuffer::new(width, height);
    let tris = triangles(mesh, &vertices);
    let (stats, samples) =
        draw_capture(&Reference, &mut fb, tris, &RasterSettings::default(), |frag: &Fragment| {
            let v = frag.varyings;
            let n = v.normal.normalize_or_zero();
            let sample =
                (n != Vec3::ZERO).then_some(Sample { p_view: v.p_view, n, uv: v.uv, tangent: v.attr });
            (Vec3::ZERO, sample)
        });
    Samples {
        width,
        height,
        samples,
        clip_from_view: m.clip_from_view,
        stats,
        skipped_uv_triangles: tangents.skipped,
    }
}

/// What is shown as a normal picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalShown {
    /// The interpolated normal n.
    Unperturbed,
    /// The bumped normal n' in a frame.
    Bumped(TangentFrame),
}

/// The normal of `shown` at a sample.
pub fn normal_of(s: &Sample, map: &Texture, shown: NormalShown) -> Vec3 {
    match shown {
        NormalShown::Unperturbed => s.n,
        NormalShown::Bumped(frame) => s.bumped_normal(map, frame),
    }
}

/// The normals as colours `(n + 1)/2` over the visible pixels.
pub fn normal_image(
    samples: &Samples,
    map: &Texture,
    shown: NormalShown,
    background: Vec3,
) -> image::RgbImage {
    samples.image(background, |s| (normal_of(s, map, shown) + Vec3::ONE) / 2.0)
}

/// The lesson's Blinn-Phong: [`COURSE`]'s, as lessons 4 and 7 shade — its material, its lights
/// and its eye (0, 0, 10), all used as view-space numbers as the course's framework does; kd
/// from `texture` when given, else the course's vertex colour.
pub fn shade(s: &Sample, n: Vec3, texture: Option<&Texture>) -> Vec3 {
    let kd = texture.map_or(COURSE.material.kd, |t| t.nearest(s.uv).truncate());
    COURSE.blinn_phong(&Reference, s.p_view, n, kd)
}

/// Angle between two vectors in degrees (0 when either is zero).
pub fn angle_degrees(a: Vec3, b: Vec3) -> f32 {
    let d = a.length() * b.length();
    if d == 0.0 {
        return 0.0;
    }
    (a.dot(b) / d).clamp(-1.0, 1.0).acos().to_degrees()
}

/// (6.5) How far the course's t leaves the tangent plane, in degrees: `asin(t·n)` with
/// `t·n = 2y·√(x²+z²)` for a unit normal (x, y, z). Local to the lesson: a measurement.
pub fn course_t_tilt_degrees(n: Vec3) -> f32 {
    let t = course_tbn(n).x_axis;
    // (6.5) t·n = 2y·√(x²+z²)
    (t.dot(n) / t.length().max(f32::MIN_POSITIVE)).clamp(-1.0, 1.0).asin().to_degrees()
}

/// The pixel the lesson reports on: among pixels that face the camera (n_z > 0.5), the one
/// with the steepest bump |dU| + |dV| (the first in scan order on ties); with a flat map, the
/// visible pixel nearest the image centre.
pub fn probe_pixel(samples: &Samples, map: &Texture) -> Option<(u32, u32)> {
    let mut best: Option<((u32, u32), f32)> = None;
    for (x, y, s) in samples.iter() {
        if s.n.z <= 0.5 {
            continue;
        }
        let (d_u, d_v) = s.slopes(map);
        let score = d_u.abs() + d_v.abs();
        if score > 0.0 && best.is_none_or(|(_, b)| score > b) {
            best = Some(((x, y), score));
        }
    }
    best.map(|(p, _)| p).or_else(|| {
        let c = Vec2::new(samples.width as f32, samples.height as f32) / 2.0;
        samples
            .iter()
            .map(|(x, y, _)| ((x, y), (Vec2::new(x as f32, y as f32) - c).length_squared()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(p, _)| p)
    })
}
