//! The lesson's scene: one model, one camera, the four matrices of the chain, and one vertex
//! followed through every space by hand, exactly as the rasterizer's vertex stage does it.

use crate::stages::Reference;
use glam::{Mat4, Vec3, Vec4};

use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw, RasterSettings};
use crate::transform::{look_at, orthographic, perspective, rotate_y, Frustum};
use crate::viewport::viewport;

/// The lesson's camera: above and in front of the model, looking at the world origin. Near and
/// far hug the model (radius 1 at distance 3.05) so that its depth fills the NDC cube visibly;
/// the course's near 0.1, far 50 are compared in the depth figure.
pub const EYE: Vec3 = Vec3::new(0.0, 1.2, 2.8);
/// Vertical field of view in degrees.
pub const FOV_Y: f32 = 45.0;
/// Near distance.
pub const NEAR: f32 = 1.5;
/// Far distance.
pub const FAR: f32 = 4.5;
/// The turn of the model about +y (GAMES101's angle for Spot the cow).
pub const YAW: f32 = 140.0;
/// The radius the model is fitted to.
pub const RADIUS: f32 = 1.0;

/// Whether the rasterized frame uses the perspective or the orthographic projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    /// (1.5) `M_persp = M_ortho · M_persp→ortho`.
    Perspective,
    /// (1.3) `M_ortho` of the box that the frustum cuts at the target's distance.
    Orthographic,
}

/// The model, the camera and the image size of a run.
pub struct Scene {
    /// The mesh in its own model space.
    pub mesh: Mesh,
    /// The camera.
    pub camera: Camera,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The mesh's bounding-sphere centre and radius in model space.
    pub bounds: (Vec3, f32),
    /// Model, view and (perspective) projection.
    pub matrices: Matrices,
}

/// One vertex in every space of the chain.
#[derive(Clone, Copy, Debug)]
pub struct Stages {
    /// As loaded.
    pub p_model: Vec3,
    /// After the model matrix.
    pub p_world: Vec3,
    /// After the view matrix: camera at the origin looking down −z.
    pub p_view: Vec3,
    /// After the projection matrix, homogeneous.
    pub p_clip: Vec4,
    /// After the divide by w.
    pub p_ndc: Vec3,
    /// After the viewport: pixels, y up; z is NDC z.
    pub p_screen: Vec3,
}

impl Scene {
    /// The lesson's scene for `mesh` on a `width`×`height` image.
    pub fn new(mesh: Mesh, (width, height): (u32, u32)) -> Scene {
        let camera = Camera { eye: EYE, target: Vec3::ZERO, up: Vec3::Y, fov_y: FOV_Y, near: NEAR, far: FAR };
        let bounds = mesh.bounds();
        // (1.2) The model matrix M = R_y · S · T(−centre): centre the mesh, scale it to the
        // radius, turn it. fit_to_radius is S · T(−centre).
        let world_from_model = rotate_y(YAW) * fit_to_radius(&mesh, RADIUS);
        let aspect = width as f32 / height as f32;
        // (1.2) The view matrix: translate by −eye, then rotate the camera's axes onto x, y, z.
        let view_from_world = look_at(camera.eye, camera.target, camera.up);
        // (1.5) The projection: the squish persp→ortho, then the orthographic box → cube.
        let clip_from_view = perspective(&camera.frustum(aspect));
        let matrices = Matrices { world_from_model, view_from_world, clip_from_view };
        Scene { mesh, camera, width, height, bounds, matrices }
    }

    /// W / H.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// The perspective frustum.
    pub fn frustum(&self) -> Frustum {
        self.camera.frustum(self.aspect())
    }

    /// The orthographic box with the frustum's cross-section at the target's distance, so
    /// that the model has about the same size in both projections.
    pub fn ortho_box(&self) -> Frustum {
        let d = (self.camera.target - self.camera.eye).length();
        let f = self.frustum();
        let k = d / f.near;
        Frustum { l: f.l * k, r: f.r * k, b: f.b * k, t: f.t * k, near: f.near, far: f.far }
    }

    /// The matrices of `projection`.
    pub fn matrices_for(&self, projection: Projection) -> Matrices {
        match projection {
            Projection::Perspective => self.matrices,
            Projection::Orthographic => Matrices {
                // (1.3) The orthographic box → cube.
                clip_from_view: orthographic(&self.ortho_box()),
                ..self.matrices
            },
        }
    }

    /// The seed's viewport matrix of this image.
    pub fn screen_from_ndc(&self) -> Mat4 {
        viewport(self.width, self.height)
    }

    /// `p_model` followed through every space with `m`.
    pub fn follow(&self, p_model: Vec3, m: &Matrices) -> Stages {
        follow(p_model, m, self.width, self.height)
    }

    /// Every vertex of the mesh followed with `m`.
    pub fn follow_all(&self, m: &Matrices) -> Vec<Stages> {
        self.mesh.positions.iter().map(|&p| self.follow(p, m)).collect()
    }

    /// The mesh rasterized with `projection`, shaded by its view-space normal.
    pub fn render(&self, projection: Projection) -> Framebuffer {
        render_normals(&self.mesh, &self.matrices_for(projection), self.width, self.height)
    }
}

/// (1.1) One point through the chain, one matrix at a time, as the rasterizer does it.
pub fn follow(p_model: Vec3, m: &Matrices, width: u32, height: u32) -> Stages {
    // (1.2) model → world → view.
    let p_world = m.world_from_model.transform_point3(p_model);
    let p_view = m.view_from_world.transform_point3(p_world);
    // (1.1) view → clip: a homogeneous point, w = −z_view under perspective.
    let p_clip = m.clip_from_view * p_view.extend(1.0);
    // (1.7) The perspective divide.
    let p_ndc = p_clip.truncate() / p_clip.w;
    // (1.6) The viewport: NDC → pixels, y up.
    let p_screen = viewport(width, height).transform_point3(p_ndc);
    Stages { p_model, p_world, p_view, p_clip, p_ndc, p_screen }
}

/// Background of the renders.
pub const BACKGROUND: Vec3 = Vec3::new(0.09, 0.09, 0.11);

/// The rasterizer's frame of `mesh` with `m`, shaded by the view-space normal mapped to
/// colour, `(n + 1) / 2`, on a dark background. No overlays: the golden test uses it.
pub fn render_normals(mesh: &Mesh, m: &Matrices, width: u32, height: u32) -> Framebuffer {
    render_normals_with(&Reference, mesh, m, width, height)
}

/// [`render_normals`] drawn with the stages of `stages` (the viewport (1.6) among them).
pub fn render_normals_with<S: crate::stages::Stages + ?Sized>(
    stages: &S,
    mesh: &Mesh,
    m: &Matrices,
    width: u32,
    height: u32,
) -> Framebuffer {
    let mut fb = Framebuffer::new(width, height);
    fb.clear_color(BACKGROUND);
    let vertices = vertex_stage(mesh, m);
    draw(stages, &mut fb, triangles(mesh, &vertices), &RasterSettings::default(), |frag| {
        (frag.varyings.normal.normalize_or_zero() + Vec3::ONE) * 0.5
    });
    fb
}

/// The mesh's edges, each once (a pair of vertex indices, smaller first).
pub fn unique_edges(mesh: &Mesh) -> Vec<[u32; 2]> {
    let mut edges: Vec<[u32; 2]> = mesh
        .triangles
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[2], t[0]]])
        .map(|[a, b]| if a < b { [a, b] } else { [b, a] })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// The 8 corners of a frustum in view space: near plane first (l,b), (r,b), (r,t), (l,t),
/// then the far plane in the same order. `perspective` widens the far plane by far/near.
pub fn frustum_corners(f: &Frustum, projection: Projection) -> [Vec3; 8] {
    let k = match projection {
        Projection::Perspective => f.far / f.near,
        Projection::Orthographic => 1.0,
    };
    let quad = |s: f32, z: f32| {
        [
            Vec3::new(f.l * s, f.b * s, z),
            Vec3::new(f.r * s, f.b * s, z),
            Vec3::new(f.r * s, f.t * s, z),
            Vec3::new(f.l * s, f.t * s, z),
        ]
    };
    let (n, fa) = (quad(1.0, -f.near), quad(k, -f.far));
    [n[0], n[1], n[2], n[3], fa[0], fa[1], fa[2], fa[3]]
}

/// The 12 edges of a box given by [`frustum_corners`]' order.
pub const BOX_EDGES: [[usize; 2]; 12] =
    [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]];

/// A matrix as four bracketed rows, aligned; entries that round to zero print as 0.0000.
pub fn format_matrix(m: &Mat4) -> String {
    let e = |v: f32| if v.abs() < 5e-5 { 0.0 } else { v };
    (0..4)
        .map(|i| {
            let r = m.row(i);
            format!("[ {:>9.4} {:>9.4} {:>9.4} {:>9.4} ]", e(r.x), e(r.y), e(r.z), e(r.w))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A screen coordinate with 3 decimals, or with all its digits when rounding to 3 decimals
/// would hide which pixel it is in (255.99998 is in pixel 255, not 256).
pub fn px(v: f32) -> String {
    let s = format!("{v:.3}");
    if s.parse::<f32>().map_or(true, |r| r.floor() != v.floor()) {
        format!("{v}")
    } else {
        s
    }
}

/// A vector as "(x, y, z)" with `digits` decimals.
pub fn v3(p: Vec3, digits: usize) -> String {
    format!("({:.d$}, {:.d$}, {:.d$})", p.x, p.y, p.z, d = digits)
}

/// A homogeneous point as "(x, y, z, w)".
pub fn v4(p: Vec4, digits: usize) -> String {
    format!("({:.d$}, {:.d$}, {:.d$}, {:.d$})", p.x, p.y, p.z, p.w, d = digits)
}

/// The smallest and largest of each coordinate.
pub fn ranges(points: impl Iterator<Item = Vec3>) -> (Vec3, Vec3) {
    points.fold((Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)), |(lo, hi), p| {
        (lo.min(p), hi.max(p))
    })
}
