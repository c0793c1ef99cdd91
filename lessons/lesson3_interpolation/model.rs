//! The course forum's "interpolated_shadingcoords" question: shade with the view-space
//! position (and normal) interpolated naively and perspective-correctly, and measure how far
//! the naive shading point is from the pixel's ray — on a model, and on the two big triangles.

use crate::stages::Reference;
use glam::{Vec2, Vec3};

use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw, Cull, DrawStats, RasterSettings};
use crate::transform::rotate_y;
use crate::varyings::{Interpolation, Varyings};
use crate::viewport::screen_from_ndc;

/// The model's camera: a little above, looking at the origin.
pub fn model_camera() -> Camera {
    Camera::looking_at_origin(Vec3::new(0.0, 0.85, 1.8))
}

/// A point light in view space; it falls off as 1/r².
#[derive(Clone, Copy, Debug)]
pub struct Light {
    /// Position in view space.
    pub p_view: Vec3,
    /// Intensity.
    pub intensity: f32,
}

/// The model's light: above and to the right of the camera.
pub const MODEL_LIGHT: Light = Light { p_view: Vec3::new(2.5, 3.0, 1.0), intensity: 14.0 };

/// Diffuse colour (the course's cow colour), ambient, specular and exponent.
const KD: Vec3 = Vec3::new(0.58, 0.47, 0.36);
const KA: f32 = 0.06;
const KS: f32 = 0.6;
const EXPONENT: f32 = 80.0;

/// Blinn-Phong at the view-space point `p` with normal `n` (normalized here), viewer at the
/// origin of view space.
pub fn blinn_phong(light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let n = n.normalize_or_zero();
    let to_light = light.p_view - p;
    let r2 = to_light.length_squared();
    let l = to_light / r2.sqrt();
    let v = (-p).normalize_or_zero();
    let h = (l + v).normalize_or_zero();
    let irradiance = light.intensity / r2;
    let diffuse = KD * irradiance * n.dot(l).max(0.0);
    let specular = Vec3::splat(KS * irradiance * n.dot(h).max(0.0).powf(EXPONENT));
    KD * KA + diffuse + specular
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
    /// `samples[fb.index(x, y)]`.
    pub samples: Vec<Option<ModelSample>>,
    /// What the rasterizer did.
    pub stats: DrawStats,
}

impl ModelRender {
    /// The sample at screen pixel (x, y).
    pub fn at(&self, x: u32, y: u32) -> Option<&ModelSample> {
        self.samples[self.fb.index(x, y)].as_ref()
    }

    /// Every sample of a covered pixel.
    pub fn covered(&self) -> impl Iterator<Item = &ModelSample> + '_ {
        self.samples.iter().flatten()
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
    let mut samples = vec![None; fb.color.len()];
    let settings = RasterSettings { interpolation: Interpolation::PerspectiveCorrect, cull: Cull::None };
    let stats = draw(&Reference, &mut fb, triangles(mesh, &vertices), &settings, |frag| {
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
            naive: blinn_phong(light, naive.p_view, naive.normal),
            correct: blinn_phong(light, correct.p_view, correct.normal),
            p_difference: (naive.p_view - correct.p_view).length(),
            naive_offset_px: offset(&naive),
            correct_offset_px: offset(&correct),
        };
        samples[frag.y as usize * width as usize + frag.x as usize] = Some(sample);
        sample.correct
    });
    ModelRender { fb, samples, stats }
}

/// Renders the model as the lesson shows it.
pub fn render_model(mesh: &Mesh, width: u32, height: u32) -> ModelRender {
    shade_both_ways(mesh, &model_matrices(mesh, width, height), &MODEL_LIGHT, width, height)
}
