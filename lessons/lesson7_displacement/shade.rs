//! The lesson's scene and shaders: the GAMES101 scene (camera, lights, material), heights on
//! the tutor's scale or the course's, the bump and the shader-displacement fragment shaders,
//! and true displacement of a subdivided mesh.

use crate::stages::Reference;
use glam::{Vec2, Vec3};

use crate::framebuffer::Framebuffer;
use crate::games101::{self, Frame, Inputs, Shader, COURSE};
use crate::mesh::Mesh;
use crate::raster::PixelMap;
use crate::subdivide::{displace, displace_point, edges_in_order, subdivide, Displaced, Seams};
use crate::tangent::{orthonormal_frame, perturbed_normal, triangle_tangents};
use crate::texture::Texture;
use crate::varyings::Interpolation;

/// kn on the tutor's scale, as a share of the model's radius R.
pub const AMPLITUDE: f32 = 0.08;

/// How heights are read and how far they move things.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HeightScale {
    /// The tutor's: `h = |RGB|/√3` in [0, 1] (bilinear), `kn` in the units of the points it
    /// moves, and the bump slope matched to the displaced surface (7.6).
    Tutor {
        /// Displacement per unit of h.
        kn: f32,
    },
    /// The course's: `h = |RGB|` on the 0–255 scale (nearest texel, up to 441), kn = 0.1,
    /// kh = 0.2, and the course's tangent frame (6.4).
    Course,
}

impl HeightScale {
    /// The displacement per unit of h.
    pub fn kn(self) -> f32 {
        match self {
            HeightScale::Tutor { kn } => kn,
            HeightScale::Course => COURSE.kn,
        }
    }

    /// h at `uv` on this scale.
    pub fn height(self, map: &Texture, uv: Vec2) -> f32 {
        match self {
            HeightScale::Tutor { .. } => tutor_height(map, uv),
            HeightScale::Course => crate::tangent::height(map, uv),
        }
    }
}

/// (7.5) The tutor's height: `|RGB|/√3` with RGB in [0, 1], bilinear; a grey texel's own
/// value, so h lies in [0, 1].
pub fn tutor_height(map: &Texture, uv: Vec2) -> f32 {
    // (7.5) h = |RGB| / √3
    map.bilinear(uv).truncate().length() / 3f32.sqrt()
}

/// Which of the two fragment shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Bump mapping: the bump normal at the point where it is.
    Bump,
    /// Displacement in the shader: the bump normal at the point moved by (7.1).
    ShaderDisplacement,
}

/// A surface point as the fragment shader sees it.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    /// The interpolated position.
    pub p: Vec3,
    /// The interpolated, renormalized (unperturbed) normal.
    pub n: Vec3,
    /// Texture coordinates.
    pub uv: Vec2,
    /// ∂p/∂u and ∂p/∂v of the triangle (6.6); zero when its uvs are degenerate.
    pub dp_du: Vec3,
    /// ∂p/∂v.
    pub dp_dv: Vec3,
}

/// Where and with which normal a fragment is lit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shaded {
    /// The shading point (moved by (7.1) in the displacement shader).
    pub p: Vec3,
    /// The bump normal.
    pub n: Vec3,
    /// The height read at the point's uv.
    pub h: f32,
}

/// The bump normal and the height at `s`.
fn bump(s: &SurfacePoint, map: &Texture, scale: HeightScale) -> (Vec3, f32) {
    let HeightScale::Tutor { kn } = scale else {
        // The course's (6.1)–(6.4): dU = kh·kn·Δh in its frame, as `tutor render` has it.
        return COURSE.bumped(&Reference, map, s.n, s.uv);
    };
    let (w, h) = (map.width as f32, map.height as f32);
    let h0 = tutor_height(map, s.uv);
    let dh_u = tutor_height(map, s.uv + Vec2::new(1.0 / w, 0.0)) - h0;
    let dh_v = tutor_height(map, s.uv + Vec2::new(0.0, 1.0 / h)) - h0;
    // The length of one texel step on the surface, along u and along v.
    let (step_u, step_v) = (s.dp_du.length() / w, s.dp_dv.length() / h);
    if !(step_u > 0.0 && step_v > 0.0 && step_u.is_finite() && step_v.is_finite()) {
        return (s.n, h0);
    }
    // (7.6) dU = kn·Δh/(|∂p/∂u|/W): the displaced surface's slope, so kh = W/|∂p/∂u|
    let (d_u, d_v) = (kn * dh_u / step_u, kn * dh_v / step_v);
    (perturbed_normal(orthonormal_frame(s.n, s.dp_du, s.dp_dv), d_u, d_v), h0)
}

/// The shading point and normal of `mode` at `s`.
pub fn shading_point(s: &SurfacePoint, map: &Texture, scale: HeightScale, mode: Mode) -> Shaded {
    let (n_bumped, h) = bump(s, map, scale);
    let p = match mode {
        Mode::Bump => s.p,
        // (7.1) p' = p + kn·n·h(u, v), along the UNPERTURBED normal s.n
        Mode::ShaderDisplacement => displace_point(s.p, s.n, scale.kn(), h),
    };
    Shaded { p, n: n_bumped, h }
}

/// The frame of the lesson: the course's scene at `size`, perspective-correct.
pub fn frame(size: (u32, u32)) -> Frame {
    Frame {
        width: size.0,
        height: size.1,
        interpolation: Interpolation::PerspectiveCorrect,
        ..Frame::default()
    }
}

/// The model's radius R: the largest distance of a vertex from its box's centre.
pub fn radius(mesh: &Mesh) -> f32 {
    let (centre, _) = mesh.bounds();
    mesh.positions.iter().map(|p| p.distance(centre)).fold(0.0, f32::max)
}

/// How many view units one model unit is in the course's scene (its model matrix scales by 2.5).
pub fn view_units_per_model_unit(frame: &Frame) -> f32 {
    games101::matrices(frame).view_from_model().transform_vector3(Vec3::X).length()
}

/// What a mapped render gives back besides the frame: the moves (7.1) made, per pixel.
pub struct Mapped {
    /// The frame.
    pub framebuffer: Framebuffer,
    /// |p' − p| at every shaded pixel.
    pub moved: PixelMap<f32>,
}

/// Renders `mesh` (with uvs) with the bump or the shader-displacement fragment shader.
pub fn render_mapped(mesh: &Mesh, map: &Texture, frame: &Frame, scale: HeightScale, mode: Mode) -> Mapped {
    let (rendered, moved) = games101::render_capture_with(&Reference, mesh, frame, |frag, n| {
        let corners = frag.vertices;
        let (dp_du, dp_dv) = triangle_tangents(corners.map(|v| v.p_view), corners.map(|v| v.uv))
            .unwrap_or((Vec3::ZERO, Vec3::ZERO));
        let s = SurfacePoint { p: frag.varyings.p_view, n, uv: frag.varyings.uv, dp_du, dp_dv };
        let shaded = shading_point(&s, map, scale, mode);
        // (7.2) Blinn-Phong at the (moved) point p' with the bump normal n'
        let colour = COURSE.blinn_phong(&Reference, shaded.p, shaded.n, frag.varyings.color);
        (colour, Some(shaded.p.distance(s.p)))
    });
    Mapped { framebuffer: rendered.framebuffer, moved }
}

/// Renders `mesh` with smooth Blinn-Phong and its own normals (games101's phong shader).
pub fn render_phong(mesh: &Mesh, frame: &Frame) -> Framebuffer {
    let inputs = Inputs { mesh, texture: None, height_map: None };
    games101::render(Shader::Phong, inputs, frame).expect("phong needs no uvs or textures").framebuffer
}

/// The counts of one subdivision level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Level {
    /// 0 for the mesh as loaded.
    pub level: u32,
    /// Vertices V.
    pub vertices: usize,
    /// Distinct edges E (vertex index pairs).
    pub edges: usize,
    /// Triangles T.
    pub triangles: usize,
}

/// Subdivides `levels` times (7.4) and records V, E and T at every level.
pub fn subdivide_counting(mesh: &Mesh, levels: u32) -> (Mesh, Vec<Level>) {
    let mut m = mesh.clone();
    let mut rows = Vec::new();
    for level in 0..=levels {
        let edges = edges_in_order(&m).len();
        rows.push(Level { level, vertices: m.positions.len(), edges, triangles: m.triangles.len() });
        if level < levels {
            m = subdivide(&m);
        }
    }
    (m, rows)
}

/// True displacement on the tutor's scale (7.3): `kn_model·h(uv)` along the vertex normals,
/// seam copies moving together.
pub fn displace_tutor(mesh: &Mesh, map: &Texture, kn_model: f32) -> crate::Result<Displaced> {
    displace(mesh, kn_model, Seams::Shared, |uv| tutor_height(map, uv))
}
