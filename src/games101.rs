//! The GAMES101 Assignment 3 scene and its five shaders, with the course's constants exactly as
//! `games101/README.md` gives them, so `tutor render --preset games101` reproduces the
//! assignment's images.

use std::sync::atomic::{AtomicUsize, Ordering};

use glam::{Mat3, Mat4, Vec2, Vec3};

use crate::error::{Result, TutorError};
use crate::framebuffer::{Colour, Framebuffer};
use crate::lanes::{Vec2x4, Vec3x4};
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage_into, Camera, Matrices};
use crate::raster::{
    draw_with, ByIndex, ClipVertex, DrawScratch, DrawStats, Fragment, FragmentShader, PassShader, PixelMap,
    RasterSettings,
};
use crate::shading::{blinn_phong_seen, Light, Material, Terms};
use crate::stages::{Reference, Stage, Stages};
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

/// The colour of a fragment whose interpolated normal is zero or not finite.
pub const BAD_NORMAL: Vec3 = Vec3::ZERO;

/// [`COURSE`]'s eye, by the name the trace uses.
pub const EYE: Vec3 = COURSE.eye;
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
        self.lit(stages, p, n, kd, &mut NoRecord)
    }

    /// [`Scene::blinn_phong`], telling `rec` the inputs and each light's terms.
    #[inline(always)]
    pub fn lit<S: Stages + ?Sized, R: Recorder>(
        &self,
        stages: &S,
        p: Vec3,
        n: Vec3,
        kd: Vec3,
        rec: &mut R,
    ) -> Vec3 {
        let m = self.with_kd(kd);
        rec.shading(p, n, &m);
        blinn_phong_seen(stages, (p, n, self.eye), &self.lights, self.ambient, &m, |light, terms| {
            rec.light(light, terms)
        })
    }

    /// (6.1)–(6.3) The bumped normal at `uv` of the height map `map` in the course's frame
    /// (6.4) at unit normal `n`, with this scene's kh and kn, and the height there.
    #[inline(always)]
    pub fn bumped<S: Stages + ?Sized>(&self, stages: &S, map: &Texture, n: Vec3, uv: Vec2) -> (Vec3, f32) {
        self.bumped_seen(stages, map, n, uv, &mut NoRecord)
    }

    /// [`Scene::bumped`], telling `rec` the texels read, the frame and the slopes.
    #[inline(always)]
    pub fn bumped_seen<S: Stages + ?Sized, R: Recorder>(
        &self,
        stages: &S,
        map: &Texture,
        n: Vec3,
        uv: Vec2,
        rec: &mut R,
    ) -> (Vec3, f32) {
        let scales = (self.kh, self.kn);
        // The first of the three reads is h(u, v) itself, which displacement moves the point by.
        let mut h = None;
        let (d_u, d_v) = height_differences_seen(stages, map, uv, scales, |read, height| {
            h.get_or_insert(height);
            rec.texel(read, Some(height))
        });
        let tbn = stages.tbn(n);
        let n_bumped = stages.perturbed_normal(tbn, d_u, d_v);
        rec.bump(tbn, d_u, d_v, n_bumped);
        (n_bumped, h.unwrap_or_else(|| height_with(stages, map, uv)))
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
    /// The lights, material and bump scales shaded with: [`COURSE`] unless the live pages'
    /// sliders moved them. The camera is always the course's.
    pub scene: Scene,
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
        Frame {
            width: 700,
            height: 700,
            angle: 140.0,
            interpolation: Interpolation::Naive,
            fit: None,
            scene: COURSE,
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

/// A finished render and what happened on the way; its colours are stored as `C` (linear
/// floats by default, 8-bit RGB for [`render_image_threads`]).
pub struct Rendered<C = Vec3> {
    /// The frame. [`render_into`] clears only the pixels the frame before drew: a pixel written
    /// here by hand may stay in the next frame (call [`Framebuffer::clear`] after writing).
    pub framebuffer: Framebuffer<C>,
    /// Triangle and fragment counts.
    pub stats: DrawStats,
    /// Fragments whose interpolated normal was zero or not finite (shaded black).
    pub bad_normals: usize,
    /// The draw's memory, kept for [`render_into`] to reuse.
    scratch: DrawScratch,
    /// The vertex stage's output, kept likewise.
    vertices: Vec<ClipVertex>,
}

impl<C: Colour> Rendered<C> {
    /// No frame yet: an empty framebuffer, which the first render allocates at its size.
    pub fn empty() -> Rendered<C> {
        Rendered {
            framebuffer: Framebuffer::blank(0, 0),
            stats: DrawStats::default(),
            bad_normals: 0,
            scratch: DrawScratch::default(),
            vertices: Vec::new(),
        }
    }

    /// The bytes the frame's buffers, the draw's scratch and the vertices hold (their capacity).
    pub fn heap_bytes(&self) -> usize {
        let vertices = self.vertices.capacity() * std::mem::size_of::<ClipVertex>();
        self.framebuffer.heap_bytes() + self.scratch.heap_bytes() + vertices
    }
}

/// What the shader reads besides the fragment: which shader, the textures it needs and the
/// scene's lights and constants.
#[derive(Clone, Copy)]
pub struct Shading<'a> {
    /// The shader.
    pub shader: Shader,
    /// The colour texture (texture shader only).
    pub texture: Option<&'a Texture>,
    /// The height map (bump and displacement only).
    pub height_map: Option<&'a Texture>,
    /// The lights, material, kh and kn (the frame's [`Frame::scene`]).
    pub scene: Scene,
}

/// One frame ready to draw: the shading, the matrices, the clip-space vertices after the
/// vertex stage (1.1) and the raster settings.
pub struct Setup<'a> {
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

impl Setup<'_> {
    /// The triangles as the draw takes them, in file order.
    pub fn triangles(&self) -> impl Iterator<Item = [ClipVertex; 3]> + '_ {
        triangles(self.mesh, &self.vertices)
    }
}

/// The frame of one shader with the stages of `stages`: checks that the shader has what it
/// needs (uvs, a texture, a height map), then runs the vertex stage.
pub fn setup<'a, S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs<'a>,
    frame: &Frame,
) -> Result<Setup<'a>> {
    setup_reusing(stages, shader, inputs, frame, Vec::new())
}

/// [`setup`] writing the vertex stage's output into `vertices`' memory.
fn setup_reusing<'a, S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs<'a>,
    frame: &Frame,
    vertices: Vec<ClipVertex>,
) -> Result<Setup<'a>> {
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
    let (matrices, vertices) = frame_vertices(stages, inputs.mesh, frame, vertices);
    let settings = RasterSettings { interpolation: frame.interpolation, ..Default::default() };
    Ok(Setup {
        shading: Shading { shader, texture, height_map, scene: frame.scene },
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
    shade_in(stages, &shading.scene, shading, shading.shader, frag, rec)
}

/// [`shade`] in `scene`, which the render passes as the constant [`COURSE`] when it is the
/// frame's, so that the compiler folds the course's numbers (and unrolls x^150) into the loop.
#[inline(always)]
fn shade_in<S: Stages + ?Sized, R: Recorder>(
    stages: &S,
    scene: &Scene,
    shading: &Shading,
    shader: Shader,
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
    Some(match shader {
        Shader::Normal => (n + Vec3::ONE) / 2.0,
        Shader::Phong => scene.lit(stages, p, n, frag.varyings.color, rec),
        Shader::Texture => {
            let kd = shading
                .texture
                .map_or(Vec3::ZERO, |t| t.nearest_seen(stages, uv, |read| rec.texel(read, None)).truncate());
            scene.lit(stages, p, n, kd, rec)
        }
        Shader::Bump => {
            shading.height_map.map_or(Vec3::ZERO, |map| scene.bumped_seen(stages, map, n, uv, rec).0)
        }
        Shader::Displacement => {
            let Some(map) = shading.height_map else { return Some(Vec3::ZERO) };
            let (n_bumped, h) = scene.bumped_seen(stages, map, n, uv, rec);
            // (7.1) p += kn·n·h(u, v), along the unperturbed normal.
            let p_displaced = stages.displaced_point(p, n, n_bumped, scene.kn, h);
            rec.displaced(p, n, h, p_displaced);
            scene.lit(stages, p_displaced, n_bumped, frag.varyings.color, rec)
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

/// [`render_into`] with the stages of `stages`, into a target of any colour type.
pub fn render_into_with<S: Stages + ?Sized, C: Colour>(
    stages: &S,
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
    target: &mut Rendered<C>,
) -> Result<()> {
    let setup = setup_reusing(stages, shader, inputs, frame, std::mem::take(&mut target.vertices))?;
    clear_target(frame, target, 1);
    let mut bad_normals = 0;
    let (fb, scratch) = (&mut target.framebuffer, &mut target.scratch);
    // One draw per shader, each with its shader a constant in the code: the loop then
    // interpolates only the attributes that shader reads and picks no shader per pixel.
    let stats = match shader {
        Shader::Normal => draw_shader::<0, S, C>(stages, &setup, fb, scratch, &mut bad_normals),
        Shader::Phong => draw_shader::<1, S, C>(stages, &setup, fb, scratch, &mut bad_normals),
        Shader::Texture => draw_shader::<2, S, C>(stages, &setup, fb, scratch, &mut bad_normals),
        Shader::Bump => draw_shader::<3, S, C>(stages, &setup, fb, scratch, &mut bad_normals),
        Shader::Displacement => draw_shader::<4, S, C>(stages, &setup, fb, scratch, &mut bad_normals),
    };
    target.stats = stats;
    target.bad_normals = bad_normals;
    target.vertices = setup.vertices;
    Ok(())
}

/// The draw of [`render_into_with`] with the shader `Shader::ALL[SHADER]`, counting the bad
/// normals in `bad_normals`.
fn draw_shader<const SHADER: usize, S: Stages + ?Sized, C: Colour>(
    stages: &S,
    setup: &Setup,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    bad_normals: &mut usize,
) -> DrawStats {
    let shading = &setup.shading;
    let tris = setup.triangles();
    if Shader::ALL[SHADER] == Shader::Bump {
        let counted = AtomicUsize::new(0);
        let bump = BumpFour::new(stages, shading, &counted);
        let stats = crate::raster::draw_with_shader(stages, fb, scratch, tris, &setup.settings, bump);
        *bad_normals += counted.into_inner();
        return stats;
    }
    // The shader written out in each closure (with the shader a constant, not a captured
    // value), which the draw calls at one place: so the compiler inlines the stages into the draw loop and, for the course's scene, folds COURSE's
    // constants into them (a third of a phong frame's time). Moved sliders take the same
    // arithmetic on the frame's numbers.
    if shading.scene == COURSE {
        draw_with(stages, fb, scratch, tris, &setup.settings, |frag: &Fragment| {
            shade_counting(stages, &COURSE, shading, Shader::ALL[SHADER], frag, bad_normals)
        })
    } else {
        draw_with(stages, fb, scratch, tris, &setup.settings, |frag: &Fragment| {
            shade_counting(stages, &shading.scene, shading, Shader::ALL[SHADER], frag, bad_normals)
        })
    }
}

/// [`shade_in`] without a recorder, counting a bad normal in `bad_normals` (drawn black).
#[inline(always)]
fn shade_counting<S: Stages + ?Sized>(
    stages: &S,
    scene: &Scene,
    shading: &Shading,
    shader: Shader,
    frag: &Fragment,
    bad_normals: &mut usize,
) -> Vec3 {
    shade_in(stages, scene, shading, shader, frag, &mut NoRecord).unwrap_or_else(|| {
        *bad_normals += 1;
        BAD_NORMAL
    })
}

/// [`render_into`] on `threads` threads (tiles of the frame drawn in parallel): the same bits
/// for every number of threads. The target's colours may be of any type, e.g. 8-bit RGB.
pub fn render_into_threads<C: Colour>(
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
    threads: usize,
    target: &mut Rendered<C>,
) -> Result<()> {
    if threads <= 1 {
        // The one-thread draw with the shader in its own closure, which the compiler inlines
        // into the draw loop (a closure the tiles also call is left out of line).
        return render_into_with(&Reference, shader, inputs, frame, target);
    }
    let setup = setup_reusing(&Reference, shader, inputs, frame, std::mem::take(&mut target.vertices))?;
    let fb = &mut target.framebuffer;
    if (fb.width, fb.height) != (frame.width, frame.height) {
        clear_target(frame, target, threads);
    }
    // The draw clears the frame, each tile on the thread that draws it.
    let bad_normals = AtomicUsize::new(0);
    let (fb, scratch) = (&mut target.framebuffer, &mut target.scratch);
    // As in `render_into_with`: one draw per shader, the shader a constant in the code.
    let stats = match shader {
        Shader::Normal => draw_shader_threads::<0, C>(&setup, fb, scratch, threads, &bad_normals),
        Shader::Phong => draw_shader_threads::<1, C>(&setup, fb, scratch, threads, &bad_normals),
        Shader::Texture => draw_shader_threads::<2, C>(&setup, fb, scratch, threads, &bad_normals),
        Shader::Bump => draw_shader_threads::<3, C>(&setup, fb, scratch, threads, &bad_normals),
        Shader::Displacement => draw_shader_threads::<4, C>(&setup, fb, scratch, threads, &bad_normals),
    };
    target.stats = stats;
    target.bad_normals = bad_normals.into_inner();
    target.vertices = setup.vertices;
    Ok(())
}

/// [`draw_shader`] on `threads` threads, the frame cleared by the draw: the triangles by index,
/// so that every thread prepares its share of them, and the bad normals counted in
/// `bad_normals` from any thread.
fn draw_shader_threads<const SHADER: usize, C: Colour>(
    setup: &Setup,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    threads: usize,
    bad_normals: &AtomicUsize,
) -> DrawStats {
    let stages = &Reference;
    let shading = &setup.shading;
    let (indices, vertices) = (&setup.mesh.triangles[..], &setup.vertices[..]);
    // Written out as `triangles` does, not `t.map(vertex)`.
    let triangle = |i: usize| {
        let t = indices[i];
        [vertices[t[0] as usize], vertices[t[1] as usize], vertices[t[2] as usize]]
    };
    let tris = ByIndex { count: indices.len(), triangle };
    let settings = &setup.settings;
    let black = || {
        bad_normals.fetch_add(1, Ordering::Relaxed);
        BAD_NORMAL
    };
    if Shader::ALL[SHADER] == Shader::Bump {
        let bump = BumpFour::new(stages, shading, bad_normals);
        return crate::raster::redraw_threads(stages, fb, scratch, tris, settings, threads, bump);
    }
    // COURSE as a constant when it is the frame's scene, as in `draw_shader`.
    if shading.scene == COURSE {
        crate::raster::redraw_threads(stages, fb, scratch, tris, settings, threads, |frag: &Fragment| {
            let colour = shade_in(stages, &COURSE, shading, Shader::ALL[SHADER], frag, &mut NoRecord);
            (colour.unwrap_or_else(black), ())
        })
    } else {
        crate::raster::redraw_threads(stages, fb, scratch, tris, settings, threads, |frag: &Fragment| {
            let colour = shade_in(stages, &shading.scene, shading, Shader::ALL[SHADER], frag, &mut NoRecord);
            (colour.unwrap_or_else(black), ())
        })
    }
}

/// The bump shader, four fragments at a time where the stages it calls are the reference's
/// ([`crate::lanes::bumped`]), one at a time elsewhere: the bits of [`shade_in`] either way. Four
/// with a normal or uv that is not finite are shaded one at a time.
struct BumpFour<'a, S: ?Sized> {
    stages: &'a S,
    shading: &'a Shading<'a>,
    bad_normals: &'a AtomicUsize,
    /// Whether the stages bump calls are all the reference's, which the lanes compute.
    lanes: bool,
}

impl<'a, S: Stages + ?Sized> BumpFour<'a, S> {
    fn new(stages: &'a S, shading: &'a Shading<'a>, bad_normals: &'a AtomicUsize) -> Self {
        let reference = stages.reference_stages();
        let lanes =
            [Stage::TexelIndex, Stage::Tbn, Stage::PerturbedNormal].iter().all(|&s| reference.contains(s));
        BumpFour { stages, shading, bad_normals, lanes }
    }

    fn one(&self, frag: &Fragment) -> Vec3 {
        let colour =
            shade_in(self.stages, &self.shading.scene, self.shading, Shader::Bump, frag, &mut NoRecord);
        colour.unwrap_or_else(|| {
            self.bad_normals.fetch_add(1, Ordering::Relaxed);
            BAD_NORMAL
        })
    }

    // Inlined into both draws' loops: called from two trait impls, it was not, and the tiles'
    // bump frame took 5% longer.
    #[inline(always)]
    fn four(&self, frags: &[Fragment; 4]) -> [Vec3; 4] {
        let scene = &self.shading.scene;
        let four = self.shading.height_map.filter(|_| self.lanes).and_then(|map| {
            let n = Vec3x4::from_vecs(frags.each_ref().map(|f| f.varyings.normal)).normalize();
            let uv = Vec2x4::from_vecs(frags.each_ref().map(|f| f.varyings.uv));
            crate::lanes::bumped(map, n, uv, scene.kh, scene.kn)
        });
        match four {
            Some(n_bumped) => n_bumped.to_vecs(),
            None => frags.each_ref().map(|f| self.one(f)),
        }
    }
}

/// On the tiles.
impl<S: Stages + Sync + ?Sized> FragmentShader for BumpFour<'_, S> {
    type Kept = ();
    const FOUR_AT_ONCE: bool = true;

    fn shade(&self, frag: &Fragment) -> (Vec3, ()) {
        (self.one(frag), ())
    }

    fn shade4(&self, frags: &[Fragment; 4]) -> [(Vec3, ()); 4] {
        self.four(frags).map(|colour| (colour, ()))
    }
}

/// On one thread.
impl<S: Stages + ?Sized> PassShader for BumpFour<'_, S> {
    const FOUR_AT_ONCE: bool = true;

    fn shade(&mut self, frag: &Fragment) -> Vec3 {
        self.one(frag)
    }

    fn shade4(&mut self, frags: &[Fragment; 4]) -> [Vec3; 4] {
        self.four(frags)
    }
}

/// [`render`] on `threads` threads.
pub fn render_threads(shader: Shader, inputs: Inputs, frame: &Frame, threads: usize) -> Result<Rendered> {
    let mut rendered = Rendered::empty();
    render_into_threads(shader, inputs, frame, threads, &mut rendered)?;
    Ok(rendered)
}

/// [`render_threads`] straight into the 8-bit image: the shader's colours are quantized as they
/// come ([`crate::framebuffer::to_rgb8`], as [`Framebuffer::to_image`] would later), so the
/// image is the same to the bit while the frame holds 11 bytes a pixel (colour 3, depth 4,
/// id 4) instead of 20. What `tutor render` draws with.
pub fn render_image_threads(
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
    threads: usize,
) -> Result<Rendered<[u8; 3]>> {
    let mut rendered = Rendered::empty();
    render_into_threads(shader, inputs, frame, threads, &mut rendered)?;
    Ok(rendered)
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
    let (_, vertices) = frame_vertices(stages, mesh, frame, Vec::new());
    clear_target(frame, &mut target, 1);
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

/// The vertex stage of `mesh` with the course's matrices (by the projection of `stages`) and
/// vertex colour.
fn frame_vertices<S: Stages + ?Sized>(
    stages: &S,
    mesh: &Mesh,
    frame: &Frame,
    mut vertices: Vec<ClipVertex>,
) -> (Matrices, Vec<ClipVertex>) {
    let m = matrices_with(stages, frame);
    vertex_stage_into(mesh, &m, &mut vertices);
    for v in &mut vertices {
        v.varyings.color = frame.scene.material.kd;
    }
    (m, vertices)
}

/// The target's framebuffer cleared, or allocated anew at the frame's size (its new pages first
/// written on `threads` threads).
fn clear_target<C: Colour>(frame: &Frame, target: &mut Rendered<C>, threads: usize) {
    let fb = &mut target.framebuffer;
    if (fb.width, fb.height) == (frame.width, frame.height) {
        // Only what the last frame drew: the rest is still clear.
        target.scratch.clear_drawn(fb);
    } else {
        // The old buffers go first: a new size never holds two frames at once.
        *fb = Framebuffer::blank(0, 0);
        *fb = Framebuffer::blank_threads(frame.width, frame.height, threads);
        target.scratch.frame_is_blank();
    }
}

fn missing(what: &str, flag: &str) -> TutorError {
    TutorError::Invalid(format!("this shader needs a {what}; give one with {flag}"))
}
