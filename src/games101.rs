//! The GAMES101 Assignment 3 scene and its five shaders, with the course's constants exactly as
//! `games101/README.md` gives them, so `tutor render --preset games101` reproduces the
//! assignment's images.

use glam::{Mat4, Vec2, Vec3};

use crate::error::{Result, TutorError};
use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw_with, ClipVertex, DrawScratch, DrawStats, Fragment, PixelMap, RasterSettings};
use crate::shading::{blinn_phong, Light, Material};
use crate::stages::{Reference, Stages};
use crate::tangent::{height_differences_with, height_with};
use crate::texture::Texture;
use crate::transform::{rotate_y, scale, translate};
use crate::varyings::Interpolation;

/// The assignment's five fragment shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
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

/// The GAMES101 scene: the camera, the two lights, the ambient light, the material and the
/// bump and displacement scales. One value, [`COURSE`], that `tutor render`, lessons 4–7 and
/// their practice pictures all read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    /// The eye in world space, looking at the origin down −z, y up.
    pub eye: Vec3,
    /// Vertical field of view in degrees.
    pub fov_y: f32,
    /// Near distance (positive).
    pub near: f32,
    /// Far distance.
    pub far: f32,
    /// The point lights, used as given against view-space points (the framework's quirk).
    pub lights: [Light; 2],
    /// Ambient intensity Ia.
    pub ambient: Vec3,
    /// ka, kd, ks and the exponent p; kd is every vertex's colour, and the texture's where
    /// there is one.
    pub material: Material,
    /// Bump scale kh.
    pub kh: f32,
    /// Normal / displacement scale kn.
    pub kn: f32,
}

/// The assignment's scene, with the course's numbers exactly as `games101/README.md` gives
/// them: eye (0, 0, 10), fov 45°, near 0.1, far 50; lights at (20, 20, 20) and (−20, 20, 0) of
/// intensity 500; Ia = 10; ka = 0.005, kd = (148, 121, 92)/255, ks = 0.7937, p = 150; kh = 0.2,
/// kn = 0.1.
pub const COURSE: Scene = Scene {
    eye: Vec3::new(0.0, 0.0, 10.0),
    fov_y: 45.0,
    near: 0.1,
    far: 50.0,
    lights: [
        Light { position: Vec3::new(20.0, 20.0, 20.0), intensity: Vec3::splat(500.0) },
        Light { position: Vec3::new(-20.0, 20.0, 0.0), intensity: Vec3::splat(500.0) },
    ],
    ambient: Vec3::splat(10.0),
    material: Material {
        ka: Vec3::splat(0.005),
        kd: Vec3::new(148.0 / 255.0, 121.0 / 255.0, 92.0 / 255.0),
        ks: Vec3::splat(0.7937),
        p: 150.0,
    },
    kh: 0.2,
    kn: 0.1,
};

/// [`COURSE`]'s lights, by the name the exercise checks use.
pub const LIGHTS: [Light; 2] = COURSE.lights;
/// [`COURSE`]'s bump scale kh, by the name the exercise checks use.
pub const KH: f32 = COURSE.kh;
/// [`COURSE`]'s normal / displacement scale kn, by the name the exercise checks use.
pub const KN: f32 = COURSE.kn;

impl Scene {
    /// The material with diffuse colour `kd` (a texel, or the interpolated vertex colour).
    #[inline]
    pub fn with_kd(&self, kd: Vec3) -> Material {
        Material { kd, ..self.material }
    }

    /// The camera: at the eye, looking at the origin, y up.
    pub fn camera(&self) -> Camera {
        Camera {
            eye: self.eye,
            target: Vec3::ZERO,
            up: Vec3::Y,
            fov_y: self.fov_y,
            near: self.near,
            far: self.far,
        }
    }

    /// The framework's view matrix: the eye moved to the origin. The camera already looks down
    /// −z with y up, so this is [`Scene::camera`]'s `look_at` without its (identity) rotation.
    pub fn view_from_world(&self) -> Mat4 {
        translate(-self.eye)
    }

    /// (4.1)–(4.4) Blinn-Phong of the scene's lights at `p` with unit normal `n` and diffuse
    /// colour `kd`, each term from its stage of `stages`; v toward the eye's world position
    /// taken as a view-space point, as the framework does.
    // Always inlined, like `blinn_phong`: with COURSE's constants the products fold away.
    #[inline(always)]
    pub fn blinn_phong<S: Stages + ?Sized>(&self, stages: &S, p: Vec3, n: Vec3, kd: Vec3) -> Vec3 {
        blinn_phong(stages, p, n, self.eye, &self.lights, self.ambient, &self.with_kd(kd))
    }

    /// (6.1)–(6.3) The bumped normal at `uv` of the height map `map` in the course's frame
    /// (6.4) at unit normal `n`, with this scene's kh and kn, and the height there.
    #[inline]
    pub fn bumped<S: Stages + ?Sized>(&self, stages: &S, map: &Texture, n: Vec3, uv: Vec2) -> (Vec3, f32) {
        let (d_u, d_v) = height_differences_with(stages, map, uv, self.kh, self.kn);
        (stages.perturbed_normal(stages.tbn(n), d_u, d_v), height_with(stages, map, uv))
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
    /// A transform applied to the model before the course's model matrix, e.g. one that fits a
    /// model that is not near the unit sphere into it; `None` (the course): the model as loaded.
    pub fit: Option<Mat4>,
}

impl Frame {
    /// The frame the lessons show `mesh` in: the course's scene at `size`, perspective-correct;
    /// a model that does not already lie in a ball of radius 2 around its origin (with a radius
    /// of at least 0.5) first fitted into the unit sphere. The sphere, the torus and Spot are
    /// used as they are.
    pub fn fitted(mesh: &Mesh, (width, height): (u32, u32)) -> Frame {
        let (centre, radius) = mesh.bounds();
        let near_the_unit_sphere = radius >= 0.5 && centre.length() + radius <= 2.0;
        Frame {
            width,
            height,
            interpolation: Interpolation::PerspectiveCorrect,
            fit: (!near_the_unit_sphere).then(|| fit_to_radius(mesh, 1.0)),
            ..Frame::default()
        }
    }
}

impl Default for Frame {
    fn default() -> Self {
        Frame { width: 700, height: 700, angle: 140.0, interpolation: Interpolation::Naive, fit: None }
    }
}

/// The model, view and projection of the assignment.
pub fn matrices(frame: &Frame) -> Matrices {
    matrices_with(&Reference, frame)
}

/// [`matrices`] with the projection of `stages` ([`Stages::perspective`]).
pub fn matrices_with<S: Stages + ?Sized>(stages: &S, frame: &Frame) -> Matrices {
    let aspect = frame.width as f32 / frame.height as f32;
    let mut world_from_model = rotate_y(frame.angle) * scale(Vec3::splat(2.5));
    if let Some(fit) = frame.fit {
        world_from_model *= fit;
    }
    Matrices {
        world_from_model,
        view_from_world: COURSE.view_from_world(),
        clip_from_view: COURSE.camera().clip_from_view_with(stages, aspect),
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

impl Rendered {
    /// No frame yet: an empty framebuffer, which the first render allocates at its size.
    fn empty() -> Rendered {
        Rendered {
            framebuffer: Framebuffer::new(0, 0),
            stats: DrawStats::default(),
            bad_normals: 0,
            scratch: DrawScratch::default(),
        }
    }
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
    let mut rendered = Rendered::empty();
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
    let vertices = begin_frame(stages, inputs.mesh, frame, target);
    let settings = RasterSettings { interpolation: frame.interpolation, ..Default::default() };
    let mut bad_normals = 0;
    let tris = triangles(inputs.mesh, &vertices);
    let fb = &mut target.framebuffer;
    // The shader written out here, not passed through `render_shaded_with`: in one closure the
    // compiler inlines the stages into the draw loop and folds COURSE's constants into them.
    let stats = draw_with(stages, fb, &mut target.scratch, tris, &settings, |frag: &Fragment| {
        let n = frag.varyings.normal.normalize();
        if !n.is_finite() {
            bad_normals += 1;
            return Vec3::ZERO;
        }
        let p = frag.varyings.p_view;
        let uv = frag.varyings.uv;
        let scene = &COURSE;
        match shader {
            Shader::Normal => (n + Vec3::ONE) / 2.0,
            Shader::Phong => scene.blinn_phong(stages, p, n, frag.varyings.color),
            Shader::Texture => {
                let kd = texture.map_or(Vec3::ZERO, |t| t.nearest_with(stages, uv).truncate());
                scene.blinn_phong(stages, p, n, kd)
            }
            Shader::Bump => height_map.map_or(Vec3::ZERO, |map| scene.bumped(stages, map, n, uv).0),
            Shader::Displacement => {
                let Some(map) = height_map else { return Vec3::ZERO };
                let (n_bumped, h) = scene.bumped(stages, map, n, uv);
                // (7.1) p += kn·n·h(u, v), along the unperturbed normal.
                let p = stages.displaced_point(p, n, n_bumped, scene.kn, h);
                scene.blinn_phong(stages, p, n_bumped, frag.varyings.color)
            }
        }
    });
    target.stats = stats;
    target.bad_normals = bad_normals;
    Ok(())
}

/// One frame of `mesh` in the course's scene with a fragment shader of one's own: the course's
/// matrices and vertex colour, the draw with `stages`, and `shade(fragment, n)` at every
/// covered pixel with n the re-normalized normal (black where that is zero or not finite).
pub fn render_shaded_with<S: Stages + ?Sized>(
    stages: &S,
    mesh: &Mesh,
    frame: &Frame,
    mut shade: impl FnMut(&Fragment, Vec3) -> Vec3,
) -> Rendered {
    let mut target = Rendered::empty();
    let vertices = begin_frame(stages, mesh, frame, &mut target);
    let settings = RasterSettings { interpolation: frame.interpolation, ..Default::default() };
    let mut bad_normals = 0;
    let tris = triangles(mesh, &vertices);
    let fb = &mut target.framebuffer;
    let stats = draw_with(stages, fb, &mut target.scratch, tris, &settings, |frag: &Fragment| {
        let n = frag.varyings.normal.normalize();
        if !n.is_finite() {
            bad_normals += 1;
            return Vec3::ZERO;
        }
        shade(frag, n)
    });
    target.stats = stats;
    target.bad_normals = bad_normals;
    target
}

/// [`render_shaded_with`] whose shader also hands back what to keep at each pixel (`None` for
/// nothing), as [`crate::raster::draw_capture`] does.
pub fn render_capture_with<S: Stages + ?Sized, T>(
    stages: &S,
    mesh: &Mesh,
    frame: &Frame,
    mut shade: impl FnMut(&Fragment, Vec3) -> (Vec3, Option<T>),
) -> (Rendered, PixelMap<T>) {
    let mut kept = PixelMap::new(frame.width, frame.height);
    let rendered = render_shaded_with(stages, mesh, frame, |frag, n| {
        let (colour, value) = shade(frag, n);
        kept.set(frag.x, frag.y, value);
        colour
    });
    (rendered, kept)
}

/// The start of every render: the vertex stage of `mesh` with the course's matrices (by the
/// projection of `stages`) and vertex colour, and the target's framebuffer cleared, or
/// allocated anew at the frame's size.
fn begin_frame<S: Stages + ?Sized>(
    stages: &S,
    mesh: &Mesh,
    frame: &Frame,
    target: &mut Rendered,
) -> Vec<ClipVertex> {
    let m = matrices_with(stages, frame);
    let mut vertices = vertex_stage(mesh, &m);
    for v in &mut vertices {
        v.varyings.color = COURSE.material.kd;
    }
    let fb = &mut target.framebuffer;
    if (fb.width, fb.height) == (frame.width, frame.height) {
        fb.clear();
    } else {
        *fb = Framebuffer::new(frame.width, frame.height);
    }
    vertices
}

fn missing(what: &str, flag: &str) -> TutorError {
    TutorError::Invalid(format!("this shader needs a {what}; give one with {flag}"))
}
