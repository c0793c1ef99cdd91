//! Lesson 1's mistakes: viewport and projection matrices as students get them wrong, each
//! written out by hand, and the hint each must get.

use glam::{Mat4, Vec4};
use tutor::learner::Functions;

use super::{assert_caught, assert_each_named, wrong};

/// A matrix written as its four rows, as on paper.
fn rows(r: [[f32; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&r).transpose()
}

/// The viewport x_s = sx·x + tx, y_s = sy·y + ty, z_s = a·z + b.
fn viewport_of(sx: f32, tx: f32, sy: f32, ty: f32, (a, b): (f32, f32)) -> Mat4 {
    rows([[sx, 0.0, 0.0, tx], [0.0, sy, 0.0, ty], [0.0, 0.0, a, b], [0.0, 0.0, 0.0, 1.0]])
}

pub fn viewport_upside_down(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    Mat4::from_cols(
        Vec4::new(w / 2.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, -h / 2.0, 0.0, 0.0),
        Vec4::Z,
        Vec4::new(w / 2.0, h / 2.0, 0.0, 1.0),
    )
}

fn viewport_typed_as_rows(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    // Rows typed into a constructor that takes columns.
    Mat4::from_cols_array_2d(&[
        [w / 2.0, 0.0, 0.0, w / 2.0],
        [0.0, h / 2.0, 0.0, h / 2.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

fn viewport_without_offset(w: u32, h: u32) -> Mat4 {
    Mat4::from_scale(glam::Vec3::new(w as f32 / 2.0, h as f32 / 2.0, 1.0))
}

fn viewport_w_and_h_swapped(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    viewport_of(h / 2.0, h / 2.0, w / 2.0, w / 2.0, (1.0, 0.0))
}

fn viewport_to_the_last_pixel_centre(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32 - 1.0, h as f32 - 1.0);
    viewport_of(w / 2.0, w / 2.0, h / 2.0, h / 2.0, (1.0, 0.0))
}

fn viewport_without_the_half(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    viewport_of(w, w, h, h, (1.0, 0.0))
}

fn viewport_z_to_window_depth(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    viewport_of(w / 2.0, w / 2.0, h / 2.0, h / 2.0, (0.5, 0.5))
}

/// glFrustum's symmetric matrix written out, with half-height `t`, the sign of its z row and
/// its bottom row given, so that each wrong version changes one thing.
fn frustum_matrix(aspect: f32, n: f32, f: f32, t: f32, z_sign: f32, w_row: Vec4) -> Mat4 {
    let r = t * aspect;
    Mat4::from_cols(
        Vec4::new(n / r, 0.0, 0.0, w_row.x),
        Vec4::new(0.0, n / t, 0.0, w_row.y),
        Vec4::new(0.0, 0.0, z_sign * -(f + n) / (f - n), w_row.z),
        Vec4::new(0.0, 0.0, z_sign * -2.0 * f * n / (f - n), w_row.w),
    )
}

fn half_height(fov: f32, n: f32) -> f32 {
    n * (fov / 2.0).to_radians().tan()
}

fn perspective_reversed_depth(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    frustum_matrix(aspect, n, f, half_height(fov, n), -1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_w_forced_to_one(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    frustum_matrix(aspect, n, f, half_height(fov, n), 1.0, Vec4::W)
}

fn perspective_fov_in_degrees(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = n * (fov / 2.0).tan();
    frustum_matrix(aspect, n, f, t, 1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_tan_of_the_whole_fov(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = n * fov.to_radians().tan();
    frustum_matrix(aspect, n, f, t, 1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_aspect_inverted(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    frustum_matrix(1.0 / aspect, n, f, half_height(fov, n), 1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_aspect_ignored(fov: f32, _aspect: f32, n: f32, f: f32) -> Mat4 {
    // Right for the course's square 700×700 image only.
    frustum_matrix(1.0, n, f, half_height(fov, n), 1.0, Vec4::new(0.0, 0.0, -1.0, 0.0))
}

fn perspective_w_equals_z(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    frustum_matrix(aspect, n, f, half_height(fov, n), 1.0, Vec4::new(0.0, 0.0, 1.0, 0.0))
}

/// The course's way, ortho · squish, with the pieces as written on paper (rows): the squish's
/// z row `squish_z` and the orthographic part as scale and translation, combined by `ortho`.
fn course_way(
    fov: f32,
    aspect: f32,
    n: f32,
    f: f32,
    squish_z: [f32; 2],
    ortho: fn(Mat4, Mat4) -> Mat4,
) -> Mat4 {
    let t = half_height(fov, n);
    let r = t * aspect;
    let squish = rows([
        [n, 0.0, 0.0, 0.0],
        [0.0, n, 0.0, 0.0],
        [0.0, 0.0, squish_z[0], squish_z[1]],
        [0.0, 0.0, -1.0, 0.0],
    ]);
    // The box [−r, r] × [−t, t] × [−f, −n], centred at z = −(n + f)/2.
    let scale = rows([
        [1.0 / r, 0.0, 0.0, 0.0],
        [0.0, 1.0 / t, 0.0, 0.0],
        [0.0, 0.0, 2.0 / (n - f), 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let translate = rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, (n + f) / 2.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    ortho(scale, translate) * squish
}

fn perspective_the_course_way(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    course_way(fov, aspect, n, f, [n + f, n * f], |s, t| s * t)
}

fn perspective_ortho_without_translation(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    course_way(fov, aspect, n, f, [n + f, n * f], |s, _| s)
}

fn perspective_ortho_translating_last(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    course_way(fov, aspect, n, f, [n + f, n * f], |s, t| t * s)
}

fn perspective_squish_z_row_negated(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    course_way(fov, aspect, n, f, [-(n + f), -n * f], |s, t| s * t)
}

fn perspective_squish_with_the_courses_minus_nf(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    course_way(fov, aspect, n, f, [n + f, -n * f], |s, t| s * t)
}

fn perspective_typed_row_by_row(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    perspective_the_course_way(fov, aspect, n, f).transpose()
}

fn perspective_squish_times_ortho(fov: f32, aspect: f32, n: f32, f: f32) -> Mat4 {
    let t = half_height(fov, n);
    let r = t * aspect;
    let squish =
        rows([[n, 0.0, 0.0, 0.0], [0.0, n, 0.0, 0.0], [0.0, 0.0, n + f, n * f], [0.0, 0.0, -1.0, 0.0]]);
    let ortho = rows([
        [1.0 / r, 0.0, 0.0, 0.0],
        [0.0, 1.0 / t, 0.0, 0.0],
        [0.0, 0.0, 2.0 / (n - f), (n + f) / (n - f)],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    squish * ortho
}

#[test]
fn the_course_way_written_here_is_right() {
    // The matrices below change one thing each in this one, so it must pass.
    let right = Functions { perspective: Some(perspective_the_course_way), ..wrong("course way") };
    assert!(super::report("lesson1", right).first_failure().is_none());
}

#[test]
fn lesson1_catches_an_upside_down_viewport() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_upside_down), ..wrong("upside-down") },
        "upside-down image",
    );
}

#[test]
fn lesson1_catches_a_viewport_typed_row_by_row() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_typed_as_rows), ..wrong("rows") },
        "transposed",
    );
}

#[test]
fn lesson1_catches_a_reversed_depth_projection() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_reversed_depth), ..wrong("reversed depth") },
        "depth is reversed",
    );
}

#[test]
fn lesson1_catches_w_forced_to_one() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_w_forced_to_one), ..wrong("w = 1") },
        "w is 1",
    );
}

#[test]
fn lesson1_catches_the_field_of_view_in_degrees() {
    assert_caught(
        "lesson1",
        Functions { perspective: Some(perspective_fov_in_degrees), ..wrong("degrees") },
        "in degrees",
    );
}

#[test]
fn lesson1_catches_a_viewport_without_its_translation() {
    assert_caught(
        "lesson1",
        Functions { viewport: Some(viewport_without_offset), ..wrong("no offset") },
        "translation",
    );
}

#[test]
fn each_lesson1_mistake_gets_its_own_hint_and_no_other() {
    let v = |f: fn(u32, u32) -> Mat4, label| Functions { viewport: Some(f), ..wrong(label) };
    let p = |f: fn(f32, f32, f32, f32) -> Mat4, label| Functions { perspective: Some(f), ..wrong(label) };
    assert_each_named(
        "lesson1",
        &[
            (
                v(viewport_upside_down, "viewport −H/2"),
                "upside-down image: NDC y = +1 must go to screen y = H",
            ),
            (v(viewport_typed_as_rows, "viewport typed as rows"), "viewport matrix came out transposed"),
            (v(viewport_without_offset, "viewport without translation"), "translation (W/2, H/2) is missing"),
            (v(viewport_w_and_h_swapped, "viewport W ↔ H"), "W and H are swapped"),
            (v(viewport_to_the_last_pixel_centre, "viewport (W − 1)/2"), "scaled by (W − 1)/2"),
            (v(viewport_without_the_half, "viewport without ½"), "factor ½ is missing"),
            (v(viewport_z_to_window_depth, "viewport z → [0, 1]"), "maps it to [0, 1]"),
            (p(perspective_reversed_depth, "near → +1"), "depth is reversed"),
            (p(perspective_w_forced_to_one, "w = 1"), "w is 1 for every point"),
            (p(perspective_w_equals_z, "w = z"), "w = z_view, which is negative"),
            (p(perspective_fov_in_degrees, "tan of degrees"), "in degrees"),
            (p(perspective_tan_of_the_whole_fov, "tan(fov)"), "tan(fov) instead of tan(fov/2)"),
            (p(perspective_aspect_inverted, "H/W"), "the aspect is inverted"),
            (p(perspective_aspect_ignored, "aspect ignored"), "the aspect is not used"),
            (p(perspective_typed_row_by_row, "projection typed as rows"), "projection came out transposed"),
            (p(perspective_squish_times_ortho, "squish · ortho"), "the product is the wrong way round"),
            (p(perspective_ortho_without_translation, "ortho without translation"), "has no translation"),
            (p(perspective_ortho_translating_last, "translate · scale"), "scales before it translates"),
            (
                p(perspective_squish_z_row_negated, "squish z row negated"),
                "squish's z row has the wrong signs",
            ),
            (p(perspective_squish_with_the_courses_minus_nf, "squish −n·f"), "near·far has the wrong sign"),
        ],
    );
}
