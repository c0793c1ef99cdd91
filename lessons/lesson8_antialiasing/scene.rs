//! The lesson's scene: the two triangles of the course's Assignment 2 (a green one in front of a
//! blue one), in clip space through the shared camera and projection, and the shaders the
//! figures compare.

use glam::{Vec2, Vec3};

use crate::antialias::{draw_samples, Pattern, SampleBuffers, SampleHit};
use crate::pipeline::{Camera, Matrices};
use crate::raster::{ClipVertex, RasterSettings};
use crate::varyings::Varyings;

/// Assignment 2's vertices, world space: the green triangle at z = −2, the blue one at z = −5.
pub const POSITIONS: [[Vec3; 3]; 2] = [
    [Vec3::new(2.0, 0.0, -2.0), Vec3::new(0.0, 2.0, -2.0), Vec3::new(-2.0, 0.0, -2.0)],
    [Vec3::new(3.5, -1.0, -5.0), Vec3::new(2.5, 1.5, -5.0), Vec3::new(-1.0, 0.5, -5.0)],
];
/// Their colours, Assignment 2's (217, 238, 185) and (185, 217, 238) over 255.
pub const COLOURS: [Vec3; 2] = [
    Vec3::new(217.0 / 255.0, 238.0 / 255.0, 185.0 / 255.0),
    Vec3::new(185.0 / 255.0, 217.0 / 255.0, 238.0 / 255.0),
];
/// The background: black, as the course clears it.
pub const BACKGROUND: Vec3 = Vec3::ZERO;

/// Assignment 2's camera: the eye at (0, 0, 5) looking down −z, fov 45°, near 0.1, far 50.
pub fn camera() -> Camera {
    Camera::looking_at_origin(Vec3::new(0.0, 0.0, 5.0))
}

/// The two triangles in clip space for an image of `size`, each vertex carrying its view-space
/// position and its triangle's colour.
pub fn triangles(size: (u32, u32)) -> Vec<[ClipVertex; 3]> {
    let m = Matrices::new(glam::Mat4::IDENTITY, &camera(), size.0 as f32 / size.1 as f32);
    let clip_from_world = m.clip_from_view * m.view_from_world;
    POSITIONS
        .iter()
        .zip(COLOURS)
        .map(|(tri, colour)| {
            tri.map(|p| ClipVertex {
                p_clip: clip_from_world * p.extend(1.0),
                varyings: Varyings {
                    p_view: m.view_from_world.transform_point3(p),
                    normal: Vec3::Z,
                    uv: Vec2::ZERO,
                    color: colour,
                    attr: glam::Vec4::ZERO,
                },
            })
        })
        .collect()
}

/// The scene drawn with `pattern` at `size`.
pub fn samples(size: (u32, u32), pattern: &Pattern) -> SampleBuffers {
    draw_samples(&triangles(size), size.0, size.1, pattern, &RasterSettings::default())
}

/// The course's shader: the triangle's colour.
pub fn flat(hit: &SampleHit) -> Vec3 {
    hit.varyings.color
}

/// Diagonal stripes across each triangle, every other one darker, 1/12 of a world unit wide
/// along view-space x (about 2 pixels at the default size): edges inside the triangles that
/// only shading per sample smooths.
pub fn striped(hit: &SampleHit) -> Vec3 {
    let p = hit.varyings.p_view;
    let k = if ((p.x + 0.6 * p.y) * 6.0).rem_euclid(1.0) < 0.5 { 1.0 } else { 0.45 };
    hit.varyings.color * k
}

/// Screen position (pixels, y up) of a world point at `size`.
pub fn project(p: Vec3, size: (u32, u32)) -> Vec2 {
    let m = Matrices::new(glam::Mat4::IDENTITY, &camera(), size.0 as f32 / size.1 as f32);
    let p_clip = m.clip_from_view * m.view_from_world * p.extend(1.0);
    crate::viewport::screen_from_ndc(p_clip.truncate() / p_clip.w, size.0, size.1).truncate()
}
