//! The checkpoints of lesson 5. Each builds a small texture whose texels it knows, asks the
//! shared lookup (`tutor::texture`) or the lesson's render, and compares with the numbers that
//! (5.1)–(5.4) give.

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
            about: "the centre of texel (2, 1) of a 4×3 texture reads that texel, nearest and bilinear",
            check: a_known_texel_has_its_colour,
        },
        Checkpoint {
            name: "v_is_flipped_row_is_one_minus_v_times_h",
            about: "(5.2) the row is ⌊(1 − v)·H⌋: v = 0.9 is near the top row, v = 0.1 near the bottom",
            check: v_is_flipped_row_is_one_minus_v_times_h,
        },
        Checkpoint {
            name: "uv_is_clamped_at_the_edges",
            about: "(5.1) u, v ∈ {−0.05, 0, 1, 1.0007} read the edge texels, never index −1 or W",
            check: uv_is_clamped_at_the_edges,
        },
        Checkpoint {
            name: "bilinear_weights_at_texel_centres_and_corners",
            about: "(5.3) s = t = 0 at a texel centre (the texel itself), ½ at a texel corner (the mean of four)",
            check: bilinear_weights_at_texel_centres_and_corners,
        },
        Checkpoint {
            name: "bilinear_is_the_weighted_mean_of_four_texels",
            about: "(5.3) at s = 0.25, t = 0.75 the colour is (1−s)(1−t)·c00 + s(1−t)·c10 + (1−s)t·c01 + st·c11",
            check: bilinear_is_the_weighted_mean_of_four_texels,
        },
        Checkpoint {
            name: "nearest_and_bilinear_agree_at_texel_centres",
            about: "(5.1), (5.3) at all 35 texel centres of a 5×7 texture both filters return the texel",
            check: nearest_and_bilinear_agree_at_texel_centres,
        },
        Checkpoint {
            name: "the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image",
            about: "(5.2) through the whole pipeline: the bottom-left texel shows at the written image's bottom-left",
            check: the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image,
        },
        Checkpoint {
            name: "the_render_reads_the_texture_at_perspective_correct_uv",
            about: "each pixel of a tilted quad shows the texture at the uv where its view ray meets the quad",
            check: the_render_reads_the_texture_at_perspective_correct_uv,
        },
        Checkpoint {
            name: "kd_from_the_texture_changes_only_the_diffuse_term",
            about: "(5.4) changing the texel changes the colour by Δkd·Σ (I/r²)·max(0, n·l), nothing else",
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
        "4×3 texture, grey except texel (column 2, row 1 from the top) = red; uv = (0.625, 0.5), its centre",
        "nearest = bilinear = (1.000, 0.000, 0.000)",
        format!("nearest = {}, bilinear = {}", rgb(near), rgb(bi)),
        "texels are stored row by row from the top, texel (i, j) at index j·W + i; a swapped W and H, a \
         column-major index or a missing v flip reads another texel",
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
        "4×5 texture (H = 5), u = 0.3, v = 0.9, 0.7, 0.5, 0.1",
        format!("rows ⌊(1 − v)·5⌋ = {expected:?}, colours of texels (1, row)"),
        format!("rows {rows:?}{}", if colours_ok { "" } else { ", colours differ" }),
        "v not flipped: row = v·H instead of (1 − v)·H. v runs up the texture, image rows run down (5.2)",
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
                wrong.push(format!("uv ({u}, {v}) → {got:?}, want {want:?}"));
            }
        }
        // Along the diagonal the four corners: bilinear clamps to the edge texel as well.
        let uv = Vec2::splat(u);
        let bi = texture.bilinear(uv);
        let corner = texture.texel(columns[a], rows[a]);
        if max_diff(bi, corner) > 1e-5 {
            wrong.push(format!("bilinear at uv ({u}, {u}) = {}, want corner {}", rgb(bi), rgb(corner)));
        }
    }
    Outcome::check(
        wrong.is_empty(),
        "4×3 texture, u and v each in {−0.05, 0, 1, 1.0007}: 16 nearest lookups and 4 bilinear ones",
        "columns 0, 0, 3, 3 and rows 2, 2, 0, 0, with those texels' colours",
        if wrong.is_empty() { "all 20 as expected".to_string() } else { wrong.join("; ") },
        "uv not clamped: index −1 or W. Clamp u and v to [0, 1] first, then the index to W − 1 and H − 1, \
         because u = 1 gives ⌊1·W⌋ = W, one past the last column (5.1)",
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
        "4×4 texture; the centre of texel (1, 2), uv (0.375, 0.375); the corner of texels (1..2, 1..2), uv (0.5, 0.5)",
        format!("centre: s = t = 0, colour {}; corner: block (1, 1), s = t = 0.5, colour {} (the mean)", rgb(want_centre), rgb(mean)),
        format!(
            "centre: block ({i}, {j}), s = {s:.3}, t = {t:.3}, colour {}; corner: block ({ci}, {cj}), s = {cs:.3}, t = {ct:.3}, colour {}",
            rgb(at_centre),
            rgb(at_corner)
        ),
        "bilinear without the −0.5: texel centres are at +0.5, so x = u·W − 0.5 and y = (1 − v)·H − 0.5 before \
         taking ⌊x⌋, ⌊y⌋ and the weights (5.3)",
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
        "4×4 texture, uv (0.4375, 0.4375): x = 1.25, y = 1.75",
        format!("0.5625·c(1,1) + 0.1875·c(2,1) + … = {}", rgb(want)),
        rgb(got),
        "the weights are swapped or t is measured upward: s grows toward column i + 1 (right), t toward row \
         j + 1 (down the image), c = (1−s)(1−t)·c(i,j) + s(1−t)·c(i+1,j) + (1−s)t·c(i,j+1) + st·c(i+1,j+1) (5.3)",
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
        "5×7 texture, uv at each of the 35 texel centres ((i + 0.5)/W, 1 − (j + 0.5)/H)",
        worst.0 as f64,
        0.0,
        1e-5,
        "bilinear without the −0.5 (texel centres are at +0.5), or nearest rounding instead of flooring: both \
         filters must return the texel itself at its centre",
    );
    o.actual = format!("largest difference {:.2e}, at texel {:?}", worst.0, worst.1);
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
        "8×8 texture, blue only in texel (0, 7), the image's bottom-left; a quad with uv (0, 0) at its bottom-left, 64×64 px",
        "the written image is blue at column 3, row 60 (bottom-left), grey at row 3 (top-left)",
        format!("bottom-left {}, top-left {}", if bottom { "blue" } else { "not blue" }, if top { "blue" } else { "not blue" }),
        "v not flipped (row = v·H instead of (1 − v)·H), or the framebuffer (y up) written to the image without \
         its row flip: the texel of uv (0, 0) is stored in the image's bottom row (5.2)",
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
        "a quad tilted 62° away, 64×64 px, 16×16 texture with red = u, green = v; each covered pixel against \
         the texture at the uv where the pixel's view ray meets the quad",
        "over 600 covered pixels, every colour within 0.002",
        format!("{pixels} pixels, largest difference {worst:.4} at pixel {at:?}"),
        "uv interpolated with screen-space weights (naive): under perspective divide by w first, i.e. use the \
         perspective-correct weights of lesson 3 (3.2); or the lookup flips v or offsets texels wrongly",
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
        "the lesson's shading at one point, kd = texel red (1, 0, 0) against kd = texel black (0, 0, 0)",
        format!("difference ({irradiance:.4}, 0, 0), and the black texel still lit by ambient and specular"),
        format!("difference ({:.4}, {:.4}, {:.4}), black texel gives ({:.4}, {:.4}, {:.4})", delta.x, delta.y, delta.z, rest.x, rest.y, rest.z),
        "the texture must replace kd only (5.4): multiplying the whole Blinn-Phong sum by the texel, or using it \
         as ka or ks, darkens the highlight and the ambient term as well",
    )
}
