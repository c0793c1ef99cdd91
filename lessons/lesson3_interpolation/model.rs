//! The course forum's "interpolated_shadingcoords" question: shade with the view-space
//! position (and normal) interpolated naively and perspective-correctly, and measure how far
//! the naive shading point is from the pixel's ray — on a model, and on the two big triangles.

use glam::{Vec2, Vec3};

use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw_capture, Cull, DrawStats, PixelMap, RasterSettings};
use crate::shading::{blinn_phong, Light, Material};
use crate::stages::Reference;
use crate::transform::rotate_y;
use crate::varyings::{Interpolation, Varyings};
use crate::viewport::screen_from_ndc;

/// The model's camera: a little above, looking at the origin.
pub fn model_camera() -> Camera {
    Camera::looking_at_origin(Vec3::new(0.0, 0.85, 1.8))
}

/// A point light in view space of the given intensity (white); it falls off as 1/r².
pub fn lamp(p_view: Vec3, intensity: f32) -> Light {
    Light { position: p_view, intensity: Vec3::splat(intensity) }
}

/// The model's light: above and to the right of the camera.
pub const MODEL_LIGHT: Light = Light { position: Vec3::new(2.5, 3.0, 1.0), intensity: Vec3::splat(14.0) };

/// Diffuse colour (the course's cow colour).
const KD: Vec3 = Vec3::new(0.58, 0.47, 0.36);
/// The material: kd above, an ambient share of 0.06 of it (ka = 0.06·kd under Ia = 1), a white
/// highlight ks = 0.6 with exponent 80.
const MATERIAL: Material =
    Material { ka: Vec3::new(0.06 * KD.x, 0.06 * KD.y, 0.06 * KD.z), kd: KD, ks: Vec3::splat(0.6), p: 80.0 };

/// Lesson 4's Blinn-Phong (4.1)–(4.4) at the view-space point `p` with normal `n` (normalized
/// here), the viewer at the origin of view space, ambient intensity 1.
pub fn shade(light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    blinn_phong(
        &Reference,
        p,
        n.normalize_or_zero(),
        Vec3::ZERO,
        std::slice::from_ref(light),
        Vec3::ONE,
        &MATERIAL,
    )
}

/// Per pixel of the model render: both shadings and how far each shading point is from
/// the pixel's ray.
#[derive(Clone, Copy, Debug)]
pub struct ModelSample {
    /// Shaded with naively interpolated position and normal.
    pub naive: Vec3,
    /// Shaded with perspective-correct position and normal.
    pub correct: Vec3,
    /// |p_view naive − p_view correct| in view units.
    pub p_difference: f32,
    /// Screen distance (px) from the pixel centre to where the naive p_view projects.
    pub naive_offset_px: f32,
    /// The same for the perspective-correct p_view (≈ 0).
    pub correct_offset_px: f32,
}

/// The render of the model with both modes' samples.
pub struct ModelRender {
    /// The frame (coloured perspective-correctly).
    pub fb: Framebuffer,
    /// Both shadings at every covered pixel.
    pub samples: PixelMap<ModelSample>,
    /// What the rasterizer did.
    pub stats: DrawStats,
}

impl ModelRender {
    /// The sample at screen pixel (x, y).
    pub fn at(&self, x: u32, y: u32) -> Option<&ModelSample> {
        self.samples.at(x, y)
    }

    /// Every sample of a covered pixel.
    pub fn covered(&self) -> impl Iterator<Item = &ModelSample> + '_ {
        self.samples.values()
    }
}

/// The model matrices: `mesh` fitted to radius 1 and turned 140° about y as in the course.
pub fn model_matrices(mesh: &Mesh, width: u32, height: u32) -> Matrices {
    let world_from_model = rotate_y(140.0) * fit_to_radius(mesh, 1.0);
    Matrices::new(world_from_model, &model_camera(), width as f32 / height as f32)
}

/// Renders `mesh` with `m` and shades every pixel both ways under `light`.
pub fn shade_both_ways(mesh: &Mesh, m: &Matrices, light: &Light, width: u32, height: u32) -> ModelRender {
    let vertices = vertex_stage(mesh, m);
    let mut fb = Framebuffer::new(width, height);
    let settings = RasterSettings { interpolation: Interpolation::PerspectiveCorrect, cull: Cull::None };
    let (stats, samples) = draw_capture(&Reference, &mut fb, triangles(mesh, &vertices), &settings, |frag| {
        let centre = Vec2::new(frag.x as f32 + 0.5, frag.y as f32 + 0.5);
        // Where a view-space point lands on screen: projection, (1.7) divide, (1.6) viewport.
        let offset = |v: &Varyings| {
            let p_clip = m.clip_from_view * v.p_view.extend(1.0);
            let p_screen = screen_from_ndc(p_clip.truncate() / p_clip.w, width, height);
            (p_screen.truncate() - centre).length()
        };
        // (3.1)
        let naive = frag.interpolate(Interpolation::Naive);
        // (3.2)
        let correct = frag.varyings;
        let sample = ModelSample {
            naive: shade(light, naive.p_view, naive.normal),
            correct: shade(light, correct.p_view, correct.normal),
            p_difference: (naive.p_view - correct.p_view).length(),
            naive_offset_px: offset(&naive),
            correct_offset_px: offset(&correct),
        };
        (sample.correct, Some(sample))
    });
    ModelRender { fb, samples, stats }
}

/// Renders the model as the lesson shows it.
pub fn render_model(mesh: &Mesh, width: u32, height: u32) -> ModelRender {
    shade_both_ways(mesh, &model_matrices(mesh, width, height), &MODEL_LIGHT, width, height)
}
