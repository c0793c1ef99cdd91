//! The GAMES101 Assignment 3 scene and its five shaders, with the course's constants exactly as
//! `games101/README.md` gives them, so `tutor render --preset games101` reproduces the
//! assignment's images.

use glam::{Mat3, Vec2, Vec3};

use crate::error::{Result, TutorError};
use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{triangles, vertex_stage, Matrices};
use crate::raster::{draw_with, ClipVertex, DrawScratch, DrawStats, Fragment, RasterSettings};
use crate::shading::{blinn_phong_seen, Light, Material, Terms};
use crate::stages::{Reference, Stages};
use crate::tangent::{height_differences_seen, height_with};
use crate::texture::{TexelRead, Texture};
use crate::transform::{rotate_y, scale, translate};
use crate::varyings::Interpolation;

/// The assignment's five fragment shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "native", derive(clap::ValueEnum))]
pub enum Shader {
    /// `(n + 1) / 2` as colour.
    Normal,
    /// Blinn-Phong with the vertex colour as kd.
    Phong,
    /// Blinn-Phong with kd from the texture.
    Texture,
    /// The bumped normal as colour.
    Bump,
    /// Blinn-Phong at the displaced point with the bumped normal.
    Displacement,
}

impl Shader {
    /// All five, in the assignment's order.
    pub const ALL: [Shader; 5] =
        [Shader::Normal, Shader::Phong, Shader::Texture, Shader::Bump, Shader::Displacement];

    /// The name used on the command line and for the reference images.
    pub fn name(self) -> &'static str {
        match self {
            Shader::Normal => "normal",
            Shader::Phong => "phong",
            Shader::Texture => "texture",
            Shader::Bump => "bump",
            Shader::Displacement => "displacement",
        }
    }

    /// Whether the shader reads texture coordinates.
    pub fn needs_uvs(self) -> bool {
        matches!(self, Shader::Texture | Shader::Bump | Shader::Displacement)
    }
}

/// The eye, at (0, 0, 10) looking down −z.
pub const EYE: Vec3 = Vec3::new(0.0, 0.0, 10.0);
/// The two lights, used as given against view-space points (the framework's quirk).
pub const LIGHTS: [Light; 2] = [
    Light { position: Vec3::new(20.0, 20.0, 20.0), intensity: Vec3::splat(500.0) },
    Light { position: Vec3::new(-20.0, 20.0, 0.0), intensity: Vec3::splat(500.0) },
];
/// Ambient intensity.
pub const AMBIENT: Vec3 = Vec3::splat(10.0);
/// Every vertex's colour, kd of phong, bump and displacement: (148, 121, 92)/255.
pub const VERTEX_COLOR: Vec3 = Vec3::new(148.0 / 255.0, 121.0 / 255.0, 92.0 / 255.0);
/// ka.
pub const KA: f32 = 0.005;
/// ks.
pub const KS: f32 = 0.7937;
/// The specular exponent.
pub const EXPONENT: f32 = 150.0;
/// Bump scale kh.
pub const KH: f32 = 0.2;
/// Normal / displacement scale kn.
pub const KN: f32 = 0.1;
/// The colour of a fragment whose interpolated normal is zero or not finite.
pub const BAD_NORMAL: Vec3 = Vec3::ZERO;

/// What the live pages' sliders change: the lights, the bump and displacement scales and the
/// specular exponent. The default is the assignment's constants, and with it every image is
/// the one the constants give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// The two lights (the live pages drag the first).
    pub lights: [Light; 2],
    /// Bump scale kh (6.2).
    pub kh: f32,
    /// Normal / displacement scale kn (6.2), (7.1).
    pub kn: f32,
    /// The specular exponent p (4.3).
    pub exponent: f32,
}

impl Default for Params {
    fn default() -> Self {
        Params { lights: LIGHTS, kh: KH, kn: KN, exponent: EXPONENT }
    }
}

/// The frame to render.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Width in pixels (700 in the assignment).
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The model's rotation about y in degrees (140 in the assignment).
    pub angle: f32,
    /// How attributes are interpolated (the reference interpolates naively).
    pub interpolation: Interpolation,
    /// The lights and the shading constants (the assignment's by default).
    pub params: Params,
}

impl Default for Frame {
    fn default() -> Self {
        Frame {
            width: 700,
            height: 700,
            angle: 140.0,
            interpolation: Interpolation::Naive,
            params: Params::default(),
        }
    }
}

/// The model, view and projection of the assignment.
pub fn matrices(frame: &Frame) -> Matrices {
    matrices_with(&Reference, frame)
}

/// [`matrices`] with the projection of `stages` ([`Stages::perspective`]).
pub fn matrices_with<S: Stages + ?Sized>(stages: &S, frame: &Frame) -> Matrices {
    let aspect = frame.width as f32 / frame.height as f32;
    Matrices {
        world_from_model: rotate_y(frame.angle) * scale(Vec3::splat(2.5)),
        view_from_world: translate(-EYE),
        clip_from_view: stages.perspective(45.0, aspect, 0.1, 50.0),
    }
}

/// What a render reads: the model and, for the shaders that need them, the two textures.
#[derive(Clone, Copy)]
pub struct Inputs<'a> {
    /// The model.
    pub mesh: &'a Mesh,
    /// The colour texture (texture shader).
    pub texture: Option<&'a Texture>,
    /// The height map (bump and displacement shaders).
    pub height_map: Option<&'a Texture>,
}

/// A finished render and what happened on the way.
pub struct Rendered {
    /// The frame.
    pub framebuffer: Framebuffer,
    /// Triangle and fragment counts.
    pub stats: DrawStats,
    /// Fragments whose interpolated normal was zero or not finite (shaded black).
    pub bad_normals: usize,
    /// The draw's memory, kept for [`render_into`] to reuse.
    scratch: DrawScratch,
}

/// The material of the assignment with diffuse colour `kd`.
pub fn material(kd: Vec3) -> Material {
    material_with(kd, EXPONENT)
}

/// [`material`] with the specular exponent `p`.
pub fn material_with(kd: Vec3, p: f32) -> Material {
    Material { ka: Vec3::splat(KA), kd, ks: Vec3::splat(KS), p }
}

/// What the shader reads besides the fragment: which shader, the textures it needs and the
/// lights and constants.
#[derive(Clone, Copy)]
pub struct Shading<'a> {
    /// The shader.
    pub shader: Shader,
    /// The colour texture (texture shader only).
    pub texture: Option<&'a Texture>,
    /// The height map (bump and displacement only).
    pub height_map: Option<&'a Texture>,
    /// The lights, kh, kn and the exponent.
    pub params: Params,
}

/// One frame's scene ready to draw: the shading, the matrices, the clip-space vertices after
/// the vertex stage (1.1) and the raster settings.
pub struct Scene<'a> {
    /// What the shader reads.
    pub shading: Shading<'a>,
    /// Model, view and projection.
    pub matrices: Matrices,
    /// The mesh drawn.
    pub mesh: &'a Mesh,
    /// Its vertices in clip space, with their attributes.
    pub vertices: Vec<ClipVertex>,
    /// The interpolation of the frame.
    pub settings: RasterSettings,
}

impl Scene<'_> {
    /// The triangles as the draw takes them, in file order.
    pub fn triangles(&self) -> impl Iterator<Item = [ClipVertex; 3]> + '_ {
        triangles(self.mesh, &self.vertices)
    }
}

/// The scene of one frame with the stages of `stages`: checks that the shader has what it
/// needs (uvs, a texture, a height map), then runs the vertex stage.
pub fn scene<'a, S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs<'a>,
    frame: &Frame,
) -> Result<Scene<'a>> {
    if shader.needs_uvs() {
        inputs.mesh.require_uvs(&format!("the {} shader", shader.name()))?;
    }
    let texture = match shader {
        Shader::Texture => Some(inputs.texture.ok_or_else(|| missing("texture", "--texture IMG"))?),
        _ => None,
    };
    let height_map = match shader {
        Shader::Bump | Shader::Displacement => {
            Some(inputs.height_map.ok_or_else(|| missing("height map", "--height-map IMG"))?)
        }
        _ => None,
    };
    let matrices = matrices_with(stages, frame);
    let mut vertices = vertex_stage(inputs.mesh, &matrices);
    for v in &mut vertices {
        v.varyings.color = VERTEX_COLOR;
    }
    let settings = RasterSettings { interpolation: frame.interpolation, ..Default::default() };
    Ok(Scene {
        shading: Shading { shader, texture, height_map, params: frame.params },
        matrices,
        mesh: inputs.mesh,
        vertices,
        settings,
    })
}

/// What [`shade`] tells on its way through one fragment, for `tutor trace`. Every method does
/// nothing by default, so that shading with [`NoRecord`] compiles to the plain shader.
pub trait Recorder {
    /// The interpolated normal and the unit n shaded with (not finite: the pixel is black).
    fn normal(&mut self, _interpolated: Vec3, _n: Vec3) {}
    /// A texel read; `height` is (6.1)'s h(u, v) when the texel is a height map's.
    fn texel(&mut self, _read: &TexelRead, _height: Option<f32>) {}
    /// (6.2)–(6.4) The course's frame at n, the height differences and the bumped normal.
    fn bump(&mut self, _tbn: Mat3, _d_u: f32, _d_v: f32, _n_bumped: Vec3) {}
    /// (7.1) The point `p` moved along `n` by `kn·h` to `p_displaced`.
    fn displaced(&mut self, _p: Vec3, _n: Vec3, _h: f32, _p_displaced: Vec3) {}
    /// Blinn-Phong's inputs: the shading point, the unit normal and the material.
    fn shading(&mut self, _p: Vec3, _n: Vec3, _m: &Material) {}
    /// One light's three terms (4.1)–(4.3).
    fn light(&mut self, _light: &Light, _terms: &Terms) {}
}

/// The recorder of a render: records nothing.
pub struct NoRecord;

impl Recorder for NoRecord {}

/// (6.1)–(6.4) The bumped normal at `uv` from the course's frame at unit normal `n`, and
/// the height there.
#[inline(always)]
fn bumped<S: Stages + ?Sized, R: Recorder>(
    stages: &S,
    map: &Texture,
    (n, uv): (Vec3, Vec2),
    params: &Params,
    rec: &mut R,
) -> (Vec3, f32) {
    let (d_u, d_v) =
        height_differences_seen(stages, map, uv, (params.kh, params.kn), |read, h| rec.texel(read, Some(h)));
    let tbn = stages.tbn(n);
    let n_bumped = stages.perturbed_normal(tbn, d_u, d_v);
    rec.bump(tbn, d_u, d_v, n_bumped);
    (n_bumped, height_with(stages, map, uv))
}

/// Blinn-Phong of the assignment's lights at `p` with unit normal `n` and diffuse colour `kd`.
#[inline(always)]
fn lit<S: Stages + ?Sized, R: Recorder>(
    stages: &S,
    (p, n): (Vec3, Vec3),
    kd: Vec3,
    params: &Params,
    rec: &mut R,
) -> Vec3 {
    // The assignment's exponent and lights as constants when they are the frame's, so that the
    // compiler unrolls x^150 and folds the lights' numbers (a third of a phong frame's time);
    // the same arithmetic either way, so the same bits.
    if params.exponent == EXPONENT && params.lights == LIGHTS {
        lit_with(stages, (p, n), kd, (EXPONENT, &LIGHTS), rec)
    } else {
        lit_with(stages, (p, n), kd, (params.exponent, &params.lights), rec)
    }
}

#[inline(always)]
fn lit_with<S: Stages + ?Sized, R: Recorder>(
    stages: &S,
    (p, n): (Vec3, Vec3),
    kd: Vec3,
    (exponent, lights): (f32, &[Light; 2]),
    rec: &mut R,
) -> Vec3 {
    let m = material_with(kd, exponent);
    rec.shading(p, n, &m);
    blinn_phong_seen(stages, (p, n, EYE), lights, AMBIENT, &m, |light, terms| rec.light(light, terms))
}

/// The fragment shader of the assignment: the colour of one fragment, telling `rec` the
/// steps. `None` when the interpolated normal is zero or not finite (the render draws it
/// black and counts it). Rendering and `tutor trace` both call this one function.
#[inline(always)]
pub fn shade<S: Stages + ?Sized, R: Recorder>(
    stages: &S,
    shading: &Shading,
    frag: &Fragment,
    rec: &mut R,
) -> Option<Vec3> {
    let n = frag.varyings.normal.normalize();
    rec.normal(frag.varyings.normal, n);
    if !n.is_finite() {
        return None;
    }
    let p = frag.varyings.p_view;
    let uv = frag.varyings.uv;
    let params = &shading.params;
    Some(match shading.shader {
        Shader::Normal => (n + Vec3::ONE) / 2.0,
        Shader::Phong => lit(stages, (p, n), frag.varyings.color, params, rec),
        Shader::Texture => {
            let kd = shading
                .texture
                .map_or(Vec3::ZERO, |t| t.nearest_seen(stages, uv, |read| rec.texel(read, None)).truncate());
            lit(stages, (p, n), kd, params, rec)
        }
        Shader::Bump => {
            shading.height_map.map_or(Vec3::ZERO, |map| bumped(stages, map, (n, uv), params, rec).0)
        }
        Shader::Displacement => {
            let Some(map) = shading.height_map else { return Some(Vec3::ZERO) };
            let (n_bumped, h) = bumped(stages, map, (n, uv), params, rec);
            // (7.1) p += kn·n·h(u, v), along the unperturbed normal.
            let p_displaced = stages.displaced_point(p, n, n_bumped, params.kn, h);
            rec.displaced(p, n, h, p_displaced);
            lit(stages, (p_displaced, n_bumped), frag.varyings.color, params, rec)
        }
    })
}

/// Renders one frame with one shader.
pub fn render(shader: Shader, inputs: Inputs, frame: &Frame) -> Result<Rendered> {
    render_with(&Reference, shader, inputs, frame)
}

/// [`render`] with the stages of `stages`.
pub fn render_with<S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
) -> Result<Rendered> {
    let mut rendered = Rendered {
        // Empty, so that `render_into` allocates it at the frame's size.
        framebuffer: Framebuffer::new(0, 0),
        stats: DrawStats::default(),
        bad_normals: 0,
        scratch: DrawScratch::default(),
    };
    render_into_with(stages, shader, inputs, frame, &mut rendered)?;
    Ok(rendered)
}

/// Renders one frame into the memory of an earlier one: its framebuffer is cleared (or
/// allocated anew if the size changed) and the draw's scratch is reused, so frame after frame
/// takes no fresh pages. The result is the one [`render`] returns.
pub fn render_into(shader: Shader, inputs: Inputs, frame: &Frame, target: &mut Rendered) -> Result<()> {
    render_into_with(&Reference, shader, inputs, frame, target)
}

/// [`render_into`] with the stages of `stages`.
pub fn render_into_with<S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
    target: &mut Rendered,
) -> Result<()> {
    let scene = scene(stages, shader, inputs, frame)?;
    let fb = &mut target.framebuffer;
    if (fb.width, fb.height) == (frame.width, frame.height) {
        fb.clear();
    } else {
        *fb = Framebuffer::new(frame.width, frame.height);
    }
    let mut bad_normals = 0;
    let shading = &scene.shading;
    let stats =
        draw_with(stages, fb, &mut target.scratch, scene.triangles(), &scene.settings, |frag: &Fragment| {
            shade(stages, shading, frag, &mut NoRecord).unwrap_or_else(|| {
                bad_normals += 1;
                Vec3::ZERO
            })
        });
    target.stats = stats;
    target.bad_normals = bad_normals;
    Ok(())
}

fn missing(what: &str, flag: &str) -> TutorError {
    TutorError::Invalid(format!("this shader needs a {what}; give one with {flag}"))
}
