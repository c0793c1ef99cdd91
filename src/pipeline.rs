//! The vertex stage: the MVP chain applied to a mesh, giving clip-space vertices with their
//! view-space position, normal and uv, ready for [`crate::raster::draw`].

use glam::{Mat4, Vec3};

use crate::mesh::Mesh;
use crate::raster::ClipVertex;
use crate::stages::{Reference, Stages};
use crate::transform::{look_at, normal_matrix, Frustum};
use crate::varyings::Varyings;

/// A camera: where it is, what it looks at, and its frustum.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    /// Eye position in world space.
    pub eye: Vec3,
    /// The point looked at.
    pub target: Vec3,
    /// World up.
    pub up: Vec3,
    /// Vertical field of view in degrees.
    pub fov_y: f32,
    /// Near distance (> 0).
    pub near: f32,
    /// Far distance.
    pub far: f32,
}

impl Camera {
    /// A camera at `eye` looking at the origin, fov 45°, near 0.1, far 50 (the course's).
    pub fn looking_at_origin(eye: Vec3) -> Camera {
        Camera { eye, target: Vec3::ZERO, up: Vec3::Y, fov_y: 45.0, near: 0.1, far: 50.0 }
    }

    /// `view_from_world`.
    pub fn view_from_world(&self) -> Mat4 {
        look_at(self.eye, self.target, self.up)
    }

    /// The frustum for an image of `aspect` = W/H.
    pub fn frustum(&self, aspect: f32) -> Frustum {
        Frustum::from_fov(self.fov_y, aspect, self.near, self.far)
    }

    /// `clip_from_view` for an image of `aspect` = W/H.
    pub fn clip_from_view(&self, aspect: f32) -> Mat4 {
        self.clip_from_view_with(&Reference, aspect)
    }

    /// `clip_from_view` by the projection of `stages` ([`Stages::perspective`]).
    pub fn clip_from_view_with<S: Stages + ?Sized>(&self, stages: &S, aspect: f32) -> Mat4 {
        stages.perspective(self.fov_y, aspect, self.near, self.far)
    }
}

/// The matrices of one draw.
#[derive(Clone, Copy, Debug)]
pub struct Matrices {
    /// Model.
    pub world_from_model: Mat4,
    /// View.
    pub view_from_world: Mat4,
    /// Projection.
    pub clip_from_view: Mat4,
}

impl Matrices {
    /// The matrices of `camera` on an image of `aspect`, with a model matrix.
    pub fn new(world_from_model: Mat4, camera: &Camera, aspect: f32) -> Matrices {
        Matrices::new_with(&Reference, world_from_model, camera, aspect)
    }

    /// [`Matrices::new`] with the projection of `stages`.
    pub fn new_with<S: Stages + ?Sized>(
        stages: &S,
        world_from_model: Mat4,
        camera: &Camera,
        aspect: f32,
    ) -> Matrices {
        Matrices {
            world_from_model,
            view_from_world: camera.view_from_world(),
            clip_from_view: camera.clip_from_view_with(stages, aspect),
        }
    }

    /// `view_from_model = view_from_world · world_from_model`.
    pub fn view_from_model(&self) -> Mat4 {
        self.view_from_world * self.world_from_model
    }

    /// `clip_from_model = clip_from_view · view_from_world · world_from_model`.
    pub fn clip_from_model(&self) -> Mat4 {
        self.clip_from_view * self.view_from_model()
    }
}

/// The model matrix that moves `mesh`'s bounding-sphere centre to the origin and scales it
/// to radius `radius`.
pub fn fit_to_radius(mesh: &Mesh, radius: f32) -> Mat4 {
    let (centre, r) = mesh.bounds();
    let k = if r > 0.0 { radius / r } else { 1.0 };
    crate::transform::scale(Vec3::splat(k)) * crate::transform::translate(-centre)
}

/// (1.1) The vertex stage: `p_clip = clip_from_view · view_from_world · world_from_model · p`,
/// with the view-space position, the normal through the inverse transpose, and the uv.
pub fn vertex_stage(mesh: &Mesh, m: &Matrices) -> Vec<ClipVertex> {
    let mut out = Vec::new();
    vertex_stage_into(mesh, m, &mut out);
    out
}

/// [`vertex_stage`] into `out`, reusing its memory: frame after frame takes no fresh pages.
pub fn vertex_stage_into(mesh: &Mesh, m: &Matrices, out: &mut Vec<ClipVertex>) {
    let view_from_model = m.view_from_model();
    let clip_from_model = m.clip_from_view * view_from_model;
    let n_view_from_model = normal_matrix(view_from_model);
    out.clear();
    out.extend((0..mesh.positions.len()).map(|i| {
        let p = mesh.positions[i];
        ClipVertex {
            p_clip: clip_from_model * p.extend(1.0),
            varyings: Varyings {
                p_view: view_from_model.transform_point3(p),
                normal: (n_view_from_model * mesh.normals[i]).normalize_or_zero(),
                uv: mesh.uvs.as_ref().map_or(glam::Vec2::ZERO, |uv| uv[i]),
                color: Vec3::ONE,
                attr: glam::Vec4::ZERO,
            },
        }
    }));
}

/// The mesh's triangles as clip-space vertex triples, in file order.
pub fn triangles<'a>(
    mesh: &'a Mesh,
    vertices: &'a [ClipVertex],
) -> impl Iterator<Item = [ClipVertex; 3]> + 'a {
    let vertex = move |i: u32| vertices[i as usize];
    // An array written out, not `t.map(vertex)`: that builds the 240 bytes through a copy.
    mesh.triangles.iter().map(move |t| [vertex(t[0]), vertex(t[1]), vertex(t[2])])
}
