//! Transforms of the MVP chain: model (translate, rotate, scale), view (look-at) and
//! projection (orthographic, and perspective built the course's way: persp→ortho, then ortho).
//!
//! Matrices are named by the spaces they map between and read right to left:
//! `clip_from_world = clip_from_view * view_from_world`.

use glam::{Mat4, Vec3, Vec4};

/// Translation by `t`.
pub fn translate(t: Vec3) -> Mat4 {
    Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::Z, t.extend(1.0))
}

/// Non-uniform scale by `s`.
pub fn scale(s: Vec3) -> Mat4 {
    Mat4::from_diagonal(s.extend(1.0))
}

/// Rotation about +x by `degrees` (right-handed, counter-clockwise looking down the axis).
pub fn rotate_x(degrees: f32) -> Mat4 {
    let (s, c) = degrees.to_radians().sin_cos();
    Mat4::from_cols_array_2d(&[
        [1.0, 0.0, 0.0, 0.0],
        [0.0, c, s, 0.0],
        [0.0, -s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation about +y by `degrees`: `[[c,0,s],[0,1,0],[−s,0,c]]` (rows), as in the course.
pub fn rotate_y(degrees: f32) -> Mat4 {
    let (s, c) = degrees.to_radians().sin_cos();
    // from_cols_array_2d takes columns: column 0 is (c, 0, −s).
    Mat4::from_cols_array_2d(&[
        [c, 0.0, -s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation about +z by `degrees`.
pub fn rotate_z(degrees: f32) -> Mat4 {
    let (s, c) = degrees.to_radians().sin_cos();
    Mat4::from_cols_array_2d(&[
        [c, s, 0.0, 0.0],
        [-s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// The view matrix: moves the camera at `eye`, looking at `target` with `up`, to the origin
/// looking down −z with y up. Built as a rotation after a translation by −eye.
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3) -> Mat4 {
    let g = (target - eye).normalize();
    let right = g.cross(up).normalize();
    let true_up = right.cross(g);
    // The rows of the rotation are the camera's axes: right → +x, up → +y, −gaze → +z.
    let rotation = Mat4::from_cols_array_2d(&[
        [right.x, true_up.x, -g.x, 0.0],
        [right.y, true_up.y, -g.y, 0.0],
        [right.z, true_up.z, -g.z, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    rotation * translate(-eye)
}

/// A view volume: the box [l, r] × [b, t] × [−far, −near] in view space (the camera looks
/// down −z, so the near plane is z = −near with `near > 0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frustum {
    /// Left, right, bottom, top of the box (for perspective: of the near plane).
    pub l: f32,
    /// Right.
    pub r: f32,
    /// Bottom.
    pub b: f32,
    /// Top.
    pub t: f32,
    /// Distance to the near plane (> 0).
    pub near: f32,
    /// Distance to the far plane (> near).
    pub far: f32,
}

impl Frustum {
    /// The symmetric frustum of a vertical field of view `fov_y_degrees` and `aspect` = W/H.
    pub fn from_fov(fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Self {
        // (1.8) t = n·tan(fov_y/2), r = t·aspect: the near plane's half height and half width.
        let t = near * (fov_y_degrees.to_radians() / 2.0).tan();
        let r = t * aspect;
        Frustum { l: -r, r, b: -t, t, near, far }
    }
}

/// (1.3) The orthographic projection: translate the box's centre to the origin, then scale it
/// to [−1, 1]³. The near plane z = −near lands on NDC z = −1 and the far plane on +1.
pub fn orthographic(f: &Frustum) -> Mat4 {
    let (n, fa) = (-f.near, -f.far);
    let center = Vec3::new((f.l + f.r) / 2.0, (f.b + f.t) / 2.0, (n + fa) / 2.0);
    // z: n → −1, fa → +1, so the z scale is 2/(fa − n), which is negative.
    let s = Vec3::new(2.0 / (f.r - f.l), 2.0 / (f.t - f.b), 2.0 / (fa - n));
    scale(s) * translate(-center)
}

/// (1.4) The squish persp→ortho: a point (x, y, z) on the frustum goes to
/// (near·x, near·y, (near+far)·z + near·far, −z), which after the divide by w = −z keeps the
/// near and far planes where they are and squeezes the frustum into the box.
pub fn persp_to_ortho(near: f32, far: f32) -> Mat4 {
    let (n, f) = (near, far);
    Mat4::from_cols_array_2d(&[
        [n, 0.0, 0.0, 0.0],
        [0.0, n, 0.0, 0.0],
        [0.0, 0.0, n + f, -1.0],
        [0.0, 0.0, n * f, 0.0],
    ])
}

/// (1.5) Perspective projection, the course's way: `ortho · persp→ortho`.
pub fn perspective(f: &Frustum) -> Mat4 {
    orthographic(f) * persp_to_ortho(f.near, f.far)
}

/// The closed-form (OpenGL `glFrustum`) perspective matrix, to check [`perspective`] against.
pub fn perspective_closed_form(f: &Frustum) -> Mat4 {
    let (l, r, b, t, n, fa) = (f.l, f.r, f.b, f.t, f.near, f.far);
    Mat4::from_cols_array_2d(&[
        [2.0 * n / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 * n / (t - b), 0.0, 0.0],
        [(r + l) / (r - l), (t + b) / (t - b), -(fa + n) / (fa - n), -1.0],
        [0.0, 0.0, -2.0 * fa * n / (fa - n), 0.0],
    ])
}

/// (1.10) Normals go through the inverse transpose of the matrix that moves the points.
pub fn normal_matrix(view_from_model: Mat4) -> glam::Mat3 {
    // (1.10) n' = (M⁻¹)ᵀ·n keeps n'·t' = nᵀ·M⁻¹·M·t = n·t = 0 for every tangent t.
    glam::Mat3::from_mat4(view_from_model).inverse().transpose()
}

/// The lecture's perspective matrix (GAMES101 lecture 4): n and f are the near and far planes'
/// z *coordinates* (negative), the squish's last row is (0, 0, 1, 0) and the orthographic step
/// maps near to NDC z = +1. Here only to compare with [`perspective`] (1.9).
pub fn perspective_lecture(f: &Frustum) -> Mat4 {
    // (1.9) the lecture's n, f are coordinates: n = −near, f = −far.
    let (n, fa) = (-f.near, -f.far);
    let squish = Mat4::from_cols_array_2d(&[
        [n, 0.0, 0.0, 0.0],
        [0.0, n, 0.0, 0.0],
        [0.0, 0.0, n + fa, 1.0],
        [0.0, 0.0, -n * fa, 0.0],
    ]);
    // The box [l, r]×[b, t]×[f, n] to the cube, n → +1: z scale 2/(n − f) > 0.
    let center = Vec3::new((f.l + f.r) / 2.0, (f.b + f.t) / 2.0, (n + fa) / 2.0);
    let s = Vec3::new(2.0 / (f.r - f.l), 2.0 / (f.t - f.b), 2.0 / (n - fa));
    scale(s) * translate(-center) * squish
}
