//! The lesson's scene: a textured ground plane seen at a grazing angle, rasterized with either
//! interpolation mode, and the exact answer at every pixel from a ray–plane intersection.

use crate::stages::{Reference, Stages};
use glam::{DVec2, DVec3, DVec4, Vec2, Vec3};

use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw_capture, prepare, ClipVertex, Cull, DrawStats, PixelMap, RasterSettings};
use crate::texture::Texture;
use crate::transform::{orthographic, rotate_y, scale, Frustum};
use crate::varyings::Interpolation;

/// The default image size of the lesson's renders.
pub const DEFAULT_SIZE: (u32, u32) = (400, 300);

/// Half the side of the ground quad in world units (the quad is 6 × 6, the checker 8 × 8).
const HALF_SIDE: f32 = 3.0;

/// How the quad is turned about y, so that u changes with depth along an image row.
const YAW_DEGREES: f32 = 30.0;

/// The ground quad as two triangles: [-1, 1]² in x–z at y = 0, with plane.obj's uvs
/// (u = (x + 1)/2 along +x, v = (1 − z)/2 along −z). Two big triangles show the error best.
pub fn ground_quad() -> Mesh {
    let positions = vec![
        Vec3::new(-1.0, 0.0, 1.0),
        Vec3::new(1.0, 0.0, 1.0),
        Vec3::new(1.0, 0.0, -1.0),
        Vec3::new(-1.0, 0.0, -1.0),
    ];
    let uvs = positions.iter().map(|p| plane_uv(p.as_dvec3()).as_vec2()).collect();
    Mesh {
        path: "ground quad (2 triangles)".into(),
        normals: vec![Vec3::Y; 4],
        positions,
        uvs: Some(uvs),
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        normals_computed: false,
    }
}

/// The uv of a model-space point on the plane y = 0 (the mapping of plane.obj and the quad).
pub fn plane_uv(p_model: DVec3) -> DVec2 {
    DVec2::new((p_model.x + 1.0) / 2.0, (1.0 - p_model.z) / 2.0)
}

/// The camera low over the plane: 0.55 units up, looking down by about 12°.
pub fn grazing_camera() -> Camera {
    Camera {
        eye: Vec3::new(0.45, 2.5, 7.6),
        target: Vec3::new(0.45, 0.0, 0.5),
        up: Vec3::Y,
        fov_y: 45.0,
        near: 0.1,
        far: 50.0,
    }
}

/// A mesh on the plane y = 0 (the quad or plane.obj), its matrices and the image size.
#[derive(Clone, Debug)]
pub struct PlaneScene {
    /// The ground mesh in model space.
    pub mesh: Mesh,
    /// Model, view and projection.
    pub matrices: Matrices,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

/// The exact values where a pixel centre's ray meets the plane.
#[derive(Clone, Copy, Debug)]
pub struct Exact {
    /// The texture coordinates of the hit point.
    pub uv: DVec2,
    /// Its view depth, the distance in front of the camera along −z.
    pub view_depth: f64,
    /// Its NDC z.
    pub z_ndc: f64,
}

impl PlaneScene {
    /// The lesson's scene: `mesh` (on y = 0) scaled up and turned, under the grazing camera.
    pub fn grazing(mesh: Mesh, width: u32, height: u32) -> PlaneScene {
        let world_from_model = rotate_y(YAW_DEGREES) * scale(Vec3::new(HALF_SIDE, 1.0, HALF_SIDE));
        let aspect = width as f32 / height as f32;
        let matrices = Matrices::new(world_from_model, &grazing_camera(), aspect);
        PlaneScene { mesh, matrices, width, height }
    }

    /// The same view through an orthographic camera (every clip w is 1).
    pub fn orthographic(mesh: Mesh, width: u32, height: u32) -> PlaneScene {
        let mut scene = PlaneScene::grazing(mesh, width, height);
        let (t, r) = (2.0, 2.0 * width as f32 / height as f32);
        let box_ = Frustum { l: -r, r, b: -t, t, near: 0.1, far: 50.0 };
        scene.matrices.clip_from_view = orthographic(&box_);
        scene
    }

    /// The vertex stage's output for the mesh.
    pub fn clip_vertices(&self) -> Vec<ClipVertex> {
        vertex_stage(&self.mesh, &self.matrices)
    }

    /// The triangles in clip space, in file order.
    pub fn clip_triangles(&self) -> Vec<[ClipVertex; 3]> {
        let vertices = self.clip_vertices();
        triangles(&self.mesh, &vertices).collect()
    }

    /// The triangles' corners on screen (for drawing their edges over a picture).
    pub fn screen_triangles(&self) -> Vec<[Vec2; 3]> {
        let mut out = Vec::new();
        for tri in self.clip_triangles() {
            if let Ok((pieces, _)) = prepare(&tri, self.width, self.height, Cull::None) {
                out.extend(pieces.iter().map(|p| p.screen.v.map(|v| v.truncate())));
            }
        }
        out
    }

    /// The exact values at pixel (x, y) (screen, y up): cast the ray through the pixel centre
    /// back through the inverse projection and view, and intersect it with the plane y = 0 in
    /// model space (extended beyond the mesh). `None` when the ray meets it behind the eye.
    pub fn exact(&self, x: u32, y: u32) -> Option<Exact> {
        let m = &self.matrices;
        // Inverse of the viewport (1.6): the pixel centre in NDC.
        let x_ndc = 2.0 * (x as f64 + 0.5) / self.width as f64 - 1.0;
        let y_ndc = 2.0 * (y as f64 + 0.5) / self.height as f64 - 1.0;
        let clip_from_view = m.clip_from_view.as_dmat4();
        let view_from_clip = clip_from_view.inverse();
        let unproject = |z_ndc: f64| {
            let p = view_from_clip * DVec4::new(x_ndc, y_ndc, z_ndc, 1.0);
            p.truncate() / p.w
        };
        // The points of the pixel's ray on the near and far planes, in view space.
        let (near_view, far_view) = (unproject(-1.0), unproject(1.0));
        let model_from_view = m.view_from_model().as_dmat4().inverse();
        let origin = model_from_view.transform_point3(near_view);
        let dir = model_from_view.transform_point3(far_view) - origin;
        // Ray–plane: origin.y + t·dir.y = 0.
        let t = -origin.y / dir.y;
        if !(t.is_finite() && t >= 0.0) {
            return None;
        }
        let p_model = origin + dir * t;
        let p_view = m.view_from_model().as_dmat4().transform_point3(p_model);
        let p_clip = clip_from_view * p_view.extend(1.0);
        Some(Exact { uv: plane_uv(p_model), view_depth: -p_view.z, z_ndc: p_clip.z / p_clip.w })
    }
}

/// What the rasterizer computed at one covered pixel.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// The uv of the draw's mode (what the shader saw).
    pub uv: Vec2,
    /// (3.1) The naive uv.
    pub uv_naive: Vec2,
    /// (3.2) The perspective-correct uv.
    pub uv_correct: Vec2,
    /// (3.3) The view depth Z.
    pub view_depth: f32,
    /// W interpolated with the screen weights, α·w0 + β·w1 + γ·w2 (the wrong depth).
    pub naive_depth: f32,
    /// (3.4) The NDC z that was depth-tested.
    pub z_ndc: f32,
    /// The sum of the weights the draw used.
    pub weight_sum: f32,
    /// Screen-space (α, β, γ).
    pub bary_screen: Vec3,
    /// The triangle that won the pixel.
    pub triangle: usize,
}

/// A rendered plane: the frame, and per pixel the sample of the winner.
pub struct PlaneRender {
    /// Colour, depth and ids.
    pub fb: Framebuffer,
    /// The sample of every covered pixel.
    pub samples: PixelMap<Sample>,
    /// What the rasterizer did.
    pub stats: DrawStats,
}

impl PlaneRender {
    /// The sample at screen pixel (x, y).
    pub fn at(&self, x: u32, y: u32) -> Option<&Sample> {
        self.samples.at(x, y)
    }

    /// Every covered pixel with its sample.
    pub fn covered(&self) -> impl Iterator<Item = (u32, u32, &Sample)> + '_ {
        self.samples.iter()
    }
}

/// The colour where there is no texture: u in red, v in green.
fn uv_colour(uv: Vec2) -> Vec3 {
    Vec3::new(uv.x, uv.y, 0.25)
}

/// Rasterizes the scene with `mode`, sampling `texture` bilinearly at the mode's uv (or
/// showing uv as colour), and records both modes' values at every pixel.
pub fn render(scene: &PlaneScene, texture: Option<&Texture>, mode: Interpolation) -> PlaneRender {
    render_with(&Reference, scene, texture, mode)
}

/// [`render`] with the stages of `stages`: their (3.2) weights make the uv the texture is read at.
pub fn render_with<S: Stages + ?Sized>(
    stages: &S,
    scene: &PlaneScene,
    texture: Option<&Texture>,
    mode: Interpolation,
) -> PlaneRender {
    let mut fb = Framebuffer::new(scene.width, scene.height);
    let settings = RasterSettings { interpolation: mode, cull: Cull::None };
    let (stats, samples) = draw_capture(stages, &mut fb, scene.clip_triangles(), &settings, |frag| {
        let w = Vec3::ONE / frag.inv_w;
        let sample = Sample {
            uv: frag.varyings.uv,
            // (3.1)
            uv_naive: frag.interpolate(Interpolation::Naive).uv,
            // (3.2)
            uv_correct: frag.interpolate(Interpolation::PerspectiveCorrect).uv,
            // (3.3)
            view_depth: frag.view_depth,
            naive_depth: frag.bary_screen.dot(w),
            // (3.4)
            z_ndc: frag.z_ndc,
            weight_sum: frag.bary.x + frag.bary.y + frag.bary.z,
            bary_screen: frag.bary_screen,
            triangle: frag.triangle,
        };
        let colour = match texture {
            Some(t) => t.bilinear(frag.varyings.uv).truncate(),
            None => uv_colour(frag.varyings.uv),
        };
        (colour, Some(sample))
    });
    PlaneRender { fb, samples, stats }
}

/// The background behind the plane: a dusky sky, so the horizon is visible.
pub const SKY: Vec3 = Vec3::new(0.16, 0.19, 0.25);

/// Replaces uncovered pixels of a render's image with the sky colour.
pub fn with_sky(render: &PlaneRender) -> image::RgbImage {
    let fb = &render.fb;
    crate::framebuffer::buffer_to_image(fb.width, fb.height, |x, y| {
        if fb.covered(x, y) {
            fb.get(x, y)
        } else {
            SKY
        }
    })
}
