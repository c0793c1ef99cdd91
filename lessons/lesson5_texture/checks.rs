//! The checkpoints of lesson 5. Each builds a small texture whose texels it knows, asks the
//! shared lookup (`tutor::texture`) or the lesson's render, and compares with the numbers that
//! (5.1)–(5.4) give.

use crate::t;
use glam::{Vec2, Vec3, Vec4};

use super::scene::{self, Look, Lookup};
use crate::lesson::{Checkpoint, Outcome};
use crate::pipeline::{Camera, Matrices};
use crate::texture::Filter;
use crate::transform::rotate_x;

/// The checkpoints, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "a_known_texel_has_its_colour",
            about: "lesson5-checks-a_known_texel_has_its_colour-about",
            check: a_known_texel_has_its_colour,
        },
        Checkpoint {
            name: "v_is_flipped_row_is_one_minus_v_times_h",
            about: "lesson5-checks-v_is_flipped_row_is_one_minus_v_times_h-about",
            check: v_is_flipped_row_is_one_minus_v_times_h,
        },
        Checkpoint {
            name: "uv_is_clamped_at_the_edges",
            about: "lesson5-checks-uv_is_clamped_at_the_edges-about",
            check: uv_is_clamped_at_the_edges,
        },
        Checkpoint {
            name: "bilinear_weights_at_texel_centres_and_corners",
            about: "lesson5-checks-bilinear_weights_at_texel_centres_and_corners-about",
            check: bilinear_weights_at_texel_centres_and_corners,
        },
        Checkpoint {
            name: "bilinear_is_the_weighted_mean_of_four_texels",
            about: "lesson5-checks-bilinear_is_the_weighted_mean_of_four_texels-about",
            check: bilinear_is_the_weighted_mean_of_four_texels,
        },
        Checkpoint {
            name: "nearest_and_bilinear_agree_at_texel_centres",
            about: "lesson5-checks-nearest_and_bilinear_agree_at_texel_centres-about",
            check: nearest_and_bilinear_agree_at_texel_centres,
        },
        Checkpoint {
            name: "the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image",
            about: "lesson5-checks-the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image-about",
            check: the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image,
        },
        Checkpoint {
            name: "the_render_reads_the_texture_at_perspective_correct_uv",
            about: "lesson5-checks-the_render_reads_the_texture_at_perspective_correct_uv-about",
            check: the_render_reads_the_texture_at_perspective_correct_uv,
        },
        Checkpoint {
            name: "kd_from_the_texture_changes_only_the_diffuse_term",
            about: "lesson5-checks-kd_from_the_texture_changes_only_the_diffuse_term-about",
            check: kd_from_the_texture_changes_only_the_diffuse_term,
        },
    ]
}

/// Texel (i, j) of a test texture: a colour that tells column and row apart.
fn coded(i: u32, j: u32) -> Vec3 {
    Vec3::new(0.1 + 0.2 * i as f32, 0.1 + 0.15 * j as f32, 0.05 * ((i * 7 + j * 3) % 11) as f32)
}

fn rgb(c: Vec4) -> String {
    format!("({:.3}, {:.3}, {:.3})", c.x, c.y, c.z)
}

fn max_diff(a: Vec4, b: Vec4) -> f32 {
    (a - b).abs().max_element()
}

fn a_known_texel_has_its_colour() -> Outcome {
    let red = Vec3::new(1.0, 0.0, 0.0);
    let texture = scene::texture_from_fn(4, 3, |i, j| if (i, j) == (2, 1) { red } else { Vec3::splat(0.5) });
    // The centre of column 2, row 1 from the top: u = 2.5/4, v = 1 − 1.5/3.
    let uv = Vec2::new(2.5 / 4.0, 1.0 - 1.5 / 3.0);
    let (near, bi) = (texture.nearest(uv), texture.bilinear(uv));
    let err = max_diff(near, red.extend(1.0)).max(max_diff(bi, red.extend(1.0)));
    Outcome::check(
        err <= 1e-5,
        t!("lesson5-checks-a-known-texel-has-its-colour-1"),
        t!("lesson5-checks-a-known-texel-has-its-colour-2"),
        t!("lesson5-checks-a-known-texel-has-its-colour-3", v1 = rgb(near), v2 = rgb(bi)),
        t!("lesson5-checks-a-known-texel-has-its-colour-4"),
    )
}

fn v_is_flipped_row_is_one_minus_v_times_h() -> Outcome {
    let texture = scene::texture_from_fn(4, 5, coded);
    let vs = [0.9f32, 0.7, 0.5, 0.1];
    let expected = [0i64, 1, 2, 4];
    let rows: Vec<i64> = vs.iter().map(|&v| texture.texel_index(Vec2::new(0.3, v)).1).collect();
    let colours_ok = vs
        .iter()
        .zip(expected)
        .all(|(&v, j)| max_diff(texture.nearest(Vec2::new(0.3, v)), texture.texel(1, j)) <= 1e-6);
    Outcome::check(
        rows == expected && colours_ok,
        t!("lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-1"),
        t!("lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-2", expected = format!("{:?}", expected)),
        t!(
            "lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-3",
            rows = format!("{:?}", rows),
            v2 = if colours_ok { "" } else { ", colours differ" }
        ),
        t!("lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-4"),
    )
}

fn uv_is_clamped_at_the_edges() -> Outcome {
    let texture = scene::texture_from_fn(4, 3, coded);
    let values = [-0.05f32, 0.0, 1.0, 1.0007];
    let columns = [0i64, 0, 3, 3];
    let rows = [2i64, 2, 0, 0];
    let mut wrong = Vec::new();
    for (a, &u) in values.iter().enumerate() {
        for (b, &v) in values.iter().enumerate() {
            let uv = Vec2::new(u, v);
            let got = texture.texel_index(uv);
            let want = (columns[a], rows[b]);
            let colour = texture.nearest(uv);
            if got != want || max_diff(colour, texture.texel(want.0, want.1)) > 1e-6 || !colour.is_finite() {
                wrong.push(t!(
                    "lesson5-checks-uv-is-clamped-at-the-edges-1",
                    u = u,
                    v = v,
                    got = format!("{:?}", got),
                    want = format!("{:?}", want)
                ));
            }
        }
        // Along the diagonal the four corners: bilinear clamps to the edge texel as well.
        let uv = Vec2::splat(u);
        let bi = texture.bilinear(uv);
        let corner = texture.texel(columns[a], rows[a]);
        if max_diff(bi, corner) > 1e-5 {
            wrong.push(t!(
                "lesson5-checks-uv-is-clamped-at-the-edges-2",
                u = u,
                v3 = rgb(bi),
                v4 = rgb(corner)
            ));
        }
    }
    Outcome::check(
        wrong.is_empty(),
        t!("lesson5-checks-uv-is-clamped-at-the-edges-3"),
        t!("lesson5-checks-uv-is-clamped-at-the-edges-4"),
        if wrong.is_empty() { t!("lesson5-checks-uv-is-clamped-at-the-edges-5") } else { wrong.join("; ") },
        t!("lesson5-checks-uv-is-clamped-at-the-edges-6"),
    )
}

fn bilinear_weights_at_texel_centres_and_corners() -> Outcome {
    let texture = scene::texture_from_fn(4, 4, coded);
    // The centre of texel (1, 2): u = 1.5/4, v = 1 − 2.5/4.
    let centre = Vec2::new(1.5 / 4.0, 1.0 - 2.5 / 4.0);
    let ((i, j), s, t) = texture.bilinear_weights(centre);
    let at_centre = texture.bilinear(centre);
    let want_centre = texture.texel(1, 2);
    // The corner shared by texels (1, 1), (2, 1), (1, 2), (2, 2): uv (0.5, 0.5).
    let corner = Vec2::new(0.5, 0.5);
    let ((ci, cj), cs, ct) = texture.bilinear_weights(corner);
    let at_corner = texture.bilinear(corner);
    let mean = (texture.texel(1, 1) + texture.texel(2, 1) + texture.texel(1, 2) + texture.texel(2, 2)) / 4.0;
    let centre_ok =
        max_diff(at_centre, want_centre) <= 1e-5 && (s.min(1.0 - s) <= 1e-5) && (t.min(1.0 - t) <= 1e-5);
    let corner_ok = max_diff(at_corner, mean) <= 1e-5
        && (ci, cj) == (1, 1)
        && (cs - 0.5).abs() <= 1e-5
        && (ct - 0.5).abs() <= 1e-5;
    Outcome::check(
        centre_ok && corner_ok,
        t!("lesson5-checks-bilinear-weights-at-texel-centres-and-corners-1"),
        t!(
            "lesson5-checks-bilinear-weights-at-texel-centres-and-corners-2",
            v1 = rgb(want_centre),
            v2 = rgb(mean)
        ),
        t!(
            "lesson5-checks-bilinear-weights-at-texel-centres-and-corners-3",
            i = i,
            j = j,
            s = format!("{:.3}", s),
            t = format!("{:.3}", t),
            v5 = rgb(at_centre),
            ci = ci,
            cj = cj,
            cs = format!("{:.3}", cs),
            ct = format!("{:.3}", ct),
            v10 = rgb(at_corner)
        ),
        t!("lesson5-checks-bilinear-weights-at-texel-centres-and-corners-4"),
    )
}

fn bilinear_is_the_weighted_mean_of_four_texels() -> Outcome {
    let texture = scene::texture_from_fn(4, 4, coded);
    // x = u·W − 0.5 = 1.25 and y = (1 − v)·H − 0.5 = 1.75: block (1, 1), s = 0.25, t = 0.75.
    let uv = Vec2::new(1.75 / 4.0, 1.0 - 2.25 / 4.0);
    let (s, t) = (0.25, 0.75);
    let c = |i, j| texture.texel(i, j);
    // (5.3) written out.
    let want =
        c(1, 1) * (1.0 - s) * (1.0 - t) + c(2, 1) * s * (1.0 - t) + c(1, 2) * (1.0 - s) * t + c(2, 2) * s * t;
    let got = texture.bilinear(uv);
    Outcome::check(
        max_diff(got, want) <= 1e-5,
        t!("lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-1"),
        format!("0.5625·c(1,1) + 0.1875·c(2,1) + … = {}", rgb(want)),
        rgb(got),
        t!("lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-2"),
    )
}

fn nearest_and_bilinear_agree_at_texel_centres() -> Outcome {
    let (w, h) = (5u32, 7u32);
    let texture = scene::texture_from_fn(w, h, |i, j| {
        let k = (i * 13 + j * 29 + 7) % 17;
        Vec3::new(k as f32 / 16.0, ((k * 5) % 17) as f32 / 16.0, ((k * 11) % 17) as f32 / 16.0)
    });
    let mut worst = (0.0f32, (0, 0));
    for j in 0..h {
        for i in 0..w {
            let uv = Vec2::new((i as f32 + 0.5) / w as f32, 1.0 - (j as f32 + 0.5) / h as f32);
            let d = max_diff(texture.nearest(uv), texture.bilinear(uv))
                .max(max_diff(texture.nearest(uv), texture.texel(i as i64, j as i64)));
            if d > worst.0 || !d.is_finite() {
                worst = (if d.is_finite() { d } else { f32::INFINITY }, (i, j));
            }
        }
    }
    let mut o = Outcome::close(
        t!("lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-1"),
        worst.0 as f64,
        0.0,
        1e-5,
        t!("lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-2"),
    );
    o.actual = t!(
        "lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-3",
        v1 = format!("{:.2e}", worst.0),
        v2 = format!("{:?}", worst.1)
    );
    o
}

fn the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image() -> Outcome {
    let blue = Vec3::new(0.1, 0.2, 0.9);
    // Grey, with the bottom-left texel (column 0, row 7 from the top) blue.
    let texture = scene::texture_from_fn(8, 8, |i, j| if (i, j) == (0, 7) { blue } else { Vec3::splat(0.5) });
    let render = scene::render_quad(&texture, Vec2::ZERO, Vec2::ONE, 64, Lookup::Shared(Filter::Nearest));
    let img = render.framebuffer.to_image();
    let is_blue = |x: u32, row: u32| {
        let p = img.get_pixel(x, row).0;
        p[2] > 200 && p[0] < 60
    };
    // Each texel covers 8×8 pixels; the written image's row 63 is its bottom.
    let (bottom, top) = (is_blue(3, 60), is_blue(3, 3));
    Outcome::check(
        bottom && !top,
        t!("lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-1"),
        t!("lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-2"),
        t!(
            "lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-3",
            v1 = if bottom { "blue" } else { "not blue" },
            v2 = if top { "blue" } else { "not blue" }
        ),
        t!("lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-4"),
    )
}

fn the_render_reads_the_texture_at_perspective_correct_uv() -> Outcome {
    // red = u and green = v at each texel centre. Bilinear filtering reproduces a linear ramp
    // exactly, so a pixel's colour is its uv, clamped to the outermost texel centres.
    let (w, h) = (16u32, 16u32);
    let texture = scene::texture_from_fn(w, h, |i, j| {
        Vec3::new((i as f32 + 0.5) / w as f32, 1.0 - (j as f32 + 0.5) / h as f32, 0.0)
    });
    let size = (64, 64);
    let camera = Camera::looking_at_origin(Vec3::new(0.0, 0.0, 2.6));
    let m = Matrices::new(rotate_x(-62.0), &camera, 1.0);
    let quad = scene::quad(Vec2::ZERO, Vec2::ONE);
    let render =
        scene::render(&quad, &m, size, &texture, Look::TextureOnly, Lookup::Shared(Filter::Bilinear));
    let model_from_ndc = m.clip_from_model().inverse();
    let fb = &render.framebuffer;
    let (mut worst, mut at, mut pixels) = (0.0f32, (0, 0), 0);
    for y in 0..fb.height {
        for x in 0..fb.width {
            if !fb.covered(x, y) {
                continue;
            }
            // The view ray through the pixel centre, in model space, meets the quad (z = 0) at p.
            let ndc = Vec2::new((x as f32 + 0.5) / 32.0 - 1.0, (y as f32 + 0.5) / 32.0 - 1.0);
            let a = model_from_ndc.project_point3(ndc.extend(-1.0));
            let b = model_from_ndc.project_point3(ndc.extend(1.0));
            let p = a + (b - a) * (a.z / (a.z - b.z));
            let uv = (p.truncate() + Vec2::ONE) / 2.0;
            let (lo, hi) = (0.5 / w as f32, 1.0 - 0.5 / w as f32);
            let want = Vec3::new(uv.x.clamp(lo, hi), uv.y.clamp(lo, hi), 0.0);
            let d = (fb.get(x, y) - want).abs().max_element();
            pixels += 1;
            if d > worst {
                (worst, at) = (d, (x, y));
            }
        }
    }
    let passed = pixels > 600 && worst <= 2e-3;
    Outcome::check(
        passed,
        t!("lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-1"),
        t!("lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-2"),
        t!(
            "lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-3",
            pixels = pixels,
            worst = format!("{:.4}", worst),
            at = format!("{:?}", at)
        ),
        t!("lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-4"),
    )
}

fn kd_from_the_texture_changes_only_the_diffuse_term() -> Outcome {
    let p = Vec3::new(0.2, 0.1, -scene::DISTANCE + 0.9);
    let n = Vec3::new(0.3, 0.4, 1.0).normalize();
    let (red, black) = (Vec3::X, Vec3::ZERO);
    let delta = scene::shade(p, n, red) - scene::shade(p, n, black);
    // Σ (I/r²)·max(0, n·l) by hand, for the lesson's lights.
    let irradiance: f32 = scene::LIGHTS
        .iter()
        .map(|light| {
            let to_light = light.position - p;
            light.intensity.x / to_light.length_squared() * n.dot(to_light.normalize()).max(0.0)
        })
        .sum();
    let want = Vec3::new(irradiance, 0.0, 0.0);
    let rest = scene::shade(p, n, black);
    let passed = (delta - want).abs().max_element() <= 1e-5 && rest.min_element() > 0.0;
    Outcome::check(
        passed,
        t!("lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-1"),
        t!(
            "lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-2",
            irradiance = format!("{:.4}", irradiance)
        ),
        t!(
            "lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-3",
            x = format!("{:.4}", delta.x),
            y = format!("{:.4}", delta.y),
            z = format!("{:.4}", delta.z),
            x2 = format!("{:.4}", rest.x),
            y2 = format!("{:.4}", rest.y),
            z2 = format!("{:.4}", rest.z)
        ),
        t!("lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-4"),
    )
}
