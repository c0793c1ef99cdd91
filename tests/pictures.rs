//! Each lesson's picture (`tutor run lessonN --mine`) is drawn by the real pipeline with the
//! learner's stages: a wrong function shows up in it where it would show up in a frame. Every
//! case writes its comparison figure to `target/tmp/pictures/` to look at.

use std::path::PathBuf;

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use image::RgbImage;
use tutor::learner::{Functions, Mine};
use tutor::lesson::{Number, Picture, RunContext};
use tutor::practice::{comparison_figure, picture_within};
use tutor::shading::Light;
use tutor::{lessons, Lesson, Reference, Stages};

fn lesson(n: u32) -> &'static dyn Lesson {
    lessons::find(&format!("lesson{n}")).unwrap()
}

/// Lesson `n`'s picture drawn with `functions` (theirs for lesson `n`'s stages).
fn picture(n: u32, functions: Functions, ctx: &RunContext) -> RgbImage {
    (lesson(n).exercise().picture)(&Mine::lesson(functions, n), ctx).unwrap()
}

fn reference_picture(n: u32, ctx: &RunContext) -> RgbImage {
    (lesson(n).exercise().picture)(&Reference, ctx).unwrap()
}

/// Writes lesson `n`'s comparison figure for `functions` and returns its numbers.
fn write_figure(n: u32, functions: Functions, ctx: &RunContext) -> Vec<Number> {
    // As `tutor run lessonN --mine` draws it: on a thread of its own, within a time limit.
    let limit = std::time::Duration::from_secs(60);
    let theirs = picture_within(lesson(n), Mine::lesson(functions, n), ctx, limit).unwrap();
    let (figure, stopped) = comparison_figure(lesson(n), theirs, functions.label, ctx).unwrap();
    assert!(stopped.is_ok());
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pictures");
    std::fs::create_dir_all(&dir).unwrap();
    let Picture::Png(img) = &figure.picture else { panic!("lesson {n}: not a PNG") };
    let name: String = functions.label.chars().map(|c| if c.is_alphanumeric() { c } else { '_' }).collect();
    img.save(dir.join(format!("lesson{n}_{name}.png"))).unwrap();
    figure.numbers
}

fn differing(numbers: &[Number]) -> usize {
    numbers.iter().find(|n| n.name == "pixels that differ at all").unwrap().value.parse().unwrap()
}

/// The share of pixels where `a` and `b` are equal.
fn share_equal(a: &RgbImage, b: &RgbImage) -> f64 {
    assert_eq!(a.dimensions(), b.dimensions());
    a.pixels().zip(b.pixels()).filter(|(p, q)| p == q).count() as f64 / (a.width() * a.height()) as f64
}

fn count_colour(img: &RgbImage, rgb: [u8; 3]) -> usize {
    img.pixels().filter(|p| p.0 == rgb).count()
}

/// The reference's functions, all of them, under another name.
fn named(label: &'static str) -> Functions {
    Functions::reference(label)
}

#[test]
fn every_picture_with_the_reference_functions_is_the_references() {
    let ctx = RunContext { size: Some((160, 120)), ..RunContext::default() };
    for n in 1..=7 {
        assert_eq!(picture(n, named("reference"), &ctx), reference_picture(n, &ctx), "lesson {n}");
    }
}

// Lesson 1 ---------------------------------------------------------------------------------

fn viewport_upside_down(w: u32, h: u32) -> Mat4 {
    let (w, h) = (w as f32, h as f32);
    Mat4::from_cols(
        Vec4::new(w / 2.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, -h / 2.0, 0.0, 0.0),
        Vec4::Z,
        Vec4::new(w / 2.0, h / 2.0, 0.0, 1.0),
    )
}

/// The squish's bottom row (0, 0, 1, 0): w = z_view, negative in front of the camera.
fn perspective_w_is_z(fov: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let mut m = Reference.perspective(fov, aspect, near, far);
    m.x_axis.w = 0.0;
    m.z_axis.w = 1.0;
    m
}

#[test]
fn lesson1_an_upside_down_viewport_draws_the_model_upside_down() {
    let ctx = RunContext::default();
    let f = Functions { viewport: Some(viewport_upside_down), ..named("viewport with −H/2") };
    let numbers = write_figure(1, f, &ctx);
    let (theirs, reference) = (picture(1, f, &ctx), reference_picture(1, &ctx));
    assert!(differing(&numbers) > 1000);
    // Mirrored top to bottom it is the reference's picture, but for centres on edges, where
    // the mirror turns a top edge into a bottom one.
    let flipped = image::imageops::flip_vertical(&theirs);
    let share = share_equal(&flipped, &reference);
    assert!(share > 0.99, "only {share:.4} of the flipped picture matches");
}

#[test]
fn lesson1_a_projection_with_w_equal_to_z_clips_everything_away() {
    let ctx = RunContext::default();
    let f = Functions { perspective: Some(perspective_w_is_z), ..named("w = z_view") };
    write_figure(1, f, &ctx);
    let theirs = picture(1, f, &ctx);
    // Every vertex has w < 0, behind the near plane −w ≤ z: nothing is left to draw.
    let background = *reference_picture(1, &ctx).get_pixel(0, 0);
    assert!(theirs.pixels().all(|p| *p == background), "the near-plane clip should leave an empty frame");
}

// Lesson 2 ---------------------------------------------------------------------------------

fn edges(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let e = |a: Vec2, b: Vec2| (b - a).perp_dot(p - a);
    Vec3::new(e(t[1], t[2]), e(t[2], t[0]), e(t[0], t[1])) * (t[1] - t[0]).perp_dot(t[2] - t[0]).signum()
}

fn inside_inclusive(t: [Vec2; 3], p: Vec2) -> bool {
    edges(t, p).min_element() >= 0.0
}

fn inside_strict(t: [Vec2; 3], p: Vec2) -> bool {
    edges(t, p).min_element() > 0.0
}

fn inside_counter_clockwise_only(t: [Vec2; 3], p: Vec2) -> bool {
    (t[1] - t[0]).perp_dot(t[2] - t[0]) > 0.0 && Reference.inside(t, p)
}

fn depth_test_reversed(z: f32, stored: f32) -> bool {
    z > stored
}

fn depth_test_keeps_the_farther_once_drawn(z: f32, stored: f32) -> bool {
    stored == f32::INFINITY || z > stored
}

fn bary_rotated(t: [Vec2; 3], p: Vec2) -> Vec3 {
    let b = Reference.barycentric(t, p);
    Vec3::new(b.y, b.z, b.x)
}

const MAGENTA: [u8; 3] = [255, 0, 255];
/// Lesson 2's picture enlarges each pixel to 6×6.
const ZOOM: usize = 36;

#[test]
fn lesson2_ties_on_every_edge_hit_the_fans_shared_edges_twice() {
    let ctx = RunContext::default();
    assert_eq!(
        count_colour(&reference_picture(2, &ctx), MAGENTA),
        0,
        "the reference covers each centre once"
    );
    let f = Functions { inside: Some(inside_inclusive), ..named("inside with E >= 0") };
    write_figure(2, f, &ctx);
    // The fan's 8 spokes from its centre each run through 14 pixel centres (its ring vertices
    // included), and the centre itself is in all 8 triangles: 8·14 + 1 double hits.
    assert_eq!(count_colour(&picture(2, f, &ctx), MAGENTA), (8 * 14 + 1) * ZOOM);
}

#[test]
fn lesson2_a_strict_inside_test_leaves_gaps_along_the_edges() {
    let ctx = RunContext::default();
    let f = Functions { inside: Some(inside_strict), ..named("inside with E > 0") };
    let numbers = write_figure(2, f, &ctx);
    let (theirs, reference) = (picture(2, f, &ctx), reference_picture(2, &ctx));
    assert_eq!(count_colour(&theirs, MAGENTA), 0);
    // Gaps show the background where the reference drew: on the spokes, and on the edges of
    // the two extra triangles that run through centres.
    let background = *reference.get_pixel(0, 0);
    let gaps =
        theirs.pixels().zip(reference.pixels()).filter(|(t, r)| **t == background && **r != background);
    assert!(gaps.count() >= 8 * 13 * ZOOM, "{numbers:?}");
}

#[test]
fn lesson2_counter_clockwise_only_coverage_drops_half_the_fan() {
    let ctx = RunContext::default();
    let f = Functions { inside: Some(inside_counter_clockwise_only), ..named("counter-clockwise only") };
    write_figure(2, f, &ctx);
    let (theirs, reference) = (picture(2, f, &ctx), reference_picture(2, &ctx));
    let background = *reference.get_pixel(0, 0);
    // Only the four clockwise fan triangles go, each an eighth of the fan's 28×28 centres (in
    // the square [10.5, 38.5] × [4.5, 32.5], pixels 18 to 46 × 16 to 44 of the picture), less
    // what the front triangle (counter-clockwise, drawn) hides of them; the background or the
    // triangle behind shows there.
    let (mut lost, mut outside) = (0, 0);
    for (x, row, t) in theirs.enumerate_pixels() {
        if t != reference.get_pixel(x, row) {
            let (i, j) = (x / 6, 63 - row / 6);
            let in_fan = (18..=46).contains(&i) && (16..=44).contains(&j);
            lost += (in_fan && *t == background) as usize;
            outside += !in_fan as usize;
        }
    }
    assert_eq!(outside, 0);
    assert!((250 * ZOOM..=4 * 98 * ZOOM).contains(&lost), "{} pixels lost", lost / ZOOM);
}

#[test]
fn lesson2_a_reversed_depth_test_draws_nothing_over_the_cleared_buffer() {
    let ctx = RunContext::default();
    let f = Functions { depth_test: Some(depth_test_reversed), ..named("z > stored") };
    write_figure(2, f, &ctx);
    // Nothing is farther than the cleared +∞: the frame stays empty, as it would in a render.
    let theirs = picture(2, f, &ctx);
    let background = *theirs.get_pixel(0, 0);
    assert!(theirs.pixels().all(|p| *p == background));
}

#[test]
fn lesson2_a_depth_test_that_keeps_the_farther_shows_the_hidden_triangle() {
    let ctx = RunContext::default();
    let f = Functions { depth_test: Some(depth_test_keeps_the_farther_once_drawn), ..named("farther wins") };
    write_figure(2, f, &ctx);
    let (theirs, reference) = (picture(2, f, &ctx), reference_picture(2, &ctx));
    // The fan's (33.5, 20.5), pixel (41, 32) of the picture, in the fan and in the front
    // triangle (z = 0.2 < 0.5): the reference shows the front triangle (dimmed), this test the
    // fan behind it (full brightness).
    let at = |img: &RgbImage| *img.get_pixel(41 * 6 + 3, (63 - 32) * 6 + 3);
    let (t, r) = (at(&theirs), at(&reference));
    let brightness = |p: image::Rgb<u8>| p.0.iter().map(|&c| c as u32).sum::<u32>();
    assert!(brightness(t) > brightness(r), "theirs {t:?}, reference {r:?}");
}

#[test]
fn lesson2_rotated_barycentrics_rotate_the_colours() {
    let ctx = RunContext::default();
    let f = Functions { barycentric: Some(bary_rotated), ..named("alpha beta gamma rotated") };
    write_figure(2, f, &ctx);
    let (theirs, reference) = (picture(2, f, &ctx), reference_picture(2, &ctx));
    // Coverage is the same, so every pixel's colour is the reference's with r, g, b rotated.
    let rotated = theirs.pixels().zip(reference.pixels()).filter(|(t, r)| t.0 == [r.0[1], r.0[2], r.0[0]]);
    assert_eq!(rotated.count() as u32, reference.width() * reference.height());
}

// Lesson 3 ---------------------------------------------------------------------------------

fn weights_not_normalized(b: Vec3, w: Vec3) -> Vec3 {
    b / w
}

fn weights_naive(b: Vec3, _w: Vec3) -> Vec3 {
    b
}

#[test]
fn lesson3_wrong_weights_bend_the_checkers() {
    let ctx = RunContext::default();
    let reference = reference_picture(3, &ctx);
    for f in [
        Functions { perspective_weights: Some(weights_not_normalized), ..named("bary over w") },
        Functions { perspective_weights: Some(weights_naive), ..named("screen weights") },
    ] {
        let numbers = write_figure(3, f, &ctx);
        let share = share_equal(&picture(3, f, &ctx), &reference);
        assert!(share < 0.9, "{}: {share:.3} of the picture unchanged; {numbers:?}", f.label);
    }
}

// Lessons 4 to 7 ---------------------------------------------------------------------------

fn diffuse_over_r(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length() * n.dot(d.normalize()).max(0.0)
}

fn index_v_not_flipped(uv: Vec2, w: u32, h: u32) -> (u32, u32) {
    let c = |x: f32, n: u32| ((x.clamp(0.0, 1.0) * n as f32) as u32).min(n - 1);
    (c(uv.x, w), c(uv.y, h))
}

fn tbn_as_rows(n: Vec3) -> Mat3 {
    Reference.tbn(n).transpose()
}

fn displaced_along_the_bumped_normal(p: Vec3, _n: Vec3, n_bumped: Vec3, kn: f32, h: f32) -> Vec3 {
    p + kn * n_bumped * h
}

#[test]
fn lessons4_to_7_show_a_wrong_stage_over_the_model() {
    let ctx = RunContext::default();
    let cases = [
        (4, Functions { diffuse: Some(diffuse_over_r), ..named("I over r") }, 0.3),
        (5, Functions { texel_index: Some(index_v_not_flipped), ..named("v not flipped") }, 0.1),
        (6, Functions { tbn: Some(tbn_as_rows), ..named("tbn as rows") }, 0.1),
        (
            7,
            Functions { displaced_point: Some(displaced_along_the_bumped_normal), ..named("along n'") },
            0.05,
        ),
    ];
    for (n, f, share) in cases {
        let numbers = write_figure(n, f, &ctx);
        let reference = reference_picture(n, &ctx);
        let background = *reference.get_pixel(0, 0);
        let covered = reference.pixels().filter(|p| **p != background).count();
        let changed = differing(&numbers);
        assert!(changed as f64 > share * covered as f64, "lesson {n}, {}: {changed} of {covered}", f.label);
    }
}
