//! The checkpoints of lesson 8. Each draws a scene whose coverage is known by hand through
//! `tutor::antialias` and compares with the numbers (8.1)–(8.4) give.

use glam::{Vec2, Vec3, Vec4};

use super::{figures, naive, scene};
use crate::antialias::{draw_samples, Pattern, Resolve};
use crate::lesson::{Checkpoint, Outcome};
use crate::raster::{ClipVertex, RasterSettings};
use crate::varyings::Varyings;

/// The checkpoints, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "an_edge_pixel_is_covered_by_k_of_its_n_samples",
            about: "(8.1) an edge at x = 0.3 of a pixel covers 0 of 1, 2 of 4 (2×2), 4 of 16 (4×4) and 1 of 4 (rotated) samples",
            check: an_edge_pixel_is_covered_by_k_of_its_n_samples,
        },
        Checkpoint {
            name: "a_sample_sees_what_lies_at_its_own_position",
            about: "(8.1) a single sample at (0.2, 0.7) sees a small triangle around (3.2, 2.7) in pixel (3, 2); the centre does not",
            check: a_sample_sees_what_lies_at_its_own_position,
        },
        Checkpoint {
            name: "the_pixel_is_the_mean_of_its_samples",
            about: "(8.2) red left of x = 0.3 and blue right of it, 4×4 samples: the pixel is (0.25, 0, 0.75)",
            check: the_pixel_is_the_mean_of_its_samples,
        },
        Checkpoint {
            name: "supersampled_coverage_approaches_the_triangle_area",
            about: "(8.2) the summed coverage of a triangle of area 287.3 px² is within 0.5% of it with 4×4 samples",
            check: supersampled_coverage_approaches_the_triangle_area,
        },
        Checkpoint {
            name: "msaa_shades_once_per_pixel_and_triangle",
            about: "(8.3) a 16×16 quad of two triangles with 4×4 samples: SSAA shades 4096 times, MSAA 256 + 16 = 272",
            check: msaa_shades_once_per_pixel_and_triangle,
        },
        Checkpoint {
            name: "msaa_equals_ssaa_for_flat_colours_but_not_for_stripes",
            about: "(8.3) on Assignment 2 MSAA and SSAA agree to 1e-6 with flat colours and differ by > 0.1 with stripes",
            check: msaa_equals_ssaa_for_flat_colours_but_not_for_stripes,
        },
        Checkpoint {
            name: "a_depth_per_sample_leaves_no_black_edge",
            about: "(8.4) where green covers k of 4 samples over blue: per sample (k·G + (4 − k)·B)/4, per pixel only k·G/4",
            check: a_depth_per_sample_leaves_no_black_edge,
        },
    ]
}

/// A clip-space vertex (w = 1) at NDC (x, y) with colour `c`.
fn v(x: f32, y: f32, c: Vec3) -> ClipVertex {
    ClipVertex { p_clip: Vec4::new(x, y, 0.0, 1.0), varyings: Varyings { color: c, ..Varyings::default() } }
}

/// A triangle covering NDC x < −0.4 of the view (screen x < 0.3 on a 1×1 image) and, with
/// `right`, one covering the rest.
fn split(left: Vec3, right: Option<Vec3>) -> Vec<[ClipVertex; 3]> {
    let mut tris = vec![[v(-5.0, -5.0, left), v(-0.4, -5.0, left), v(-0.4, 5.0, left)]];
    if let Some(c) = right {
        tris.push([v(-0.4, -5.0, c), v(5.0, -5.0, c), v(5.0, 5.0, c)]);
        tris.push([v(-0.4, -5.0, c), v(5.0, 5.0, c), v(-0.4, 5.0, c)]);
    }
    // The left one's slanted edge and the right ones' far corners lie outside [−1, 1]².
    tris
}

fn an_edge_pixel_is_covered_by_k_of_its_n_samples() -> Outcome {
    let tris = split(Vec3::ONE, None);
    let patterns = [Pattern::centre(), Pattern::grid(2), Pattern::grid(4), Pattern::rotated_grid()];
    let got: Vec<usize> = patterns
        .iter()
        .map(|p| draw_samples(&tris, 1, 1, p, &RasterSettings::default()).covered(0, 0))
        .collect();
    let want = vec![0, 2, 4, 1];
    Outcome::check(
        got == want,
        "a 1×1 image whose left 0.3 is covered (edge at screen x = 0.3); patterns: centre, 2×2, 4×4, rotated grid",
        "0 of 1 (x = 0.5), 2 of 4 (x = 0.25), 4 of 16 (x = 0.125), 1 of 4 (x = 0.125 of 0.125, 0.375, 0.625, 0.875)",
        format!("{got:?}"),
        "sample s of pixel (i, j) is at (i + s_x, j + s_y) (8.1): the scene moves by (0.5 − s) pixels so that the pixel \
         centre lands on the sample; a shift of s − 0.5 covers the mirrored samples",
    )
}

fn a_sample_sees_what_lies_at_its_own_position() -> Outcome {
    // A triangle around screen (3.2, 2.7) on an 8×8 image, NDC = screen/4 − 1, away from (3.5, 2.5).
    let c = Vec3::ONE;
    let ndc = |x: f32, y: f32| (x / 4.0 - 1.0, y / 4.0 - 1.0);
    let corner = |x: f32, y: f32| {
        let (a, b) = ndc(x, y);
        v(a, b, c)
    };
    let tri = [corner(3.05, 2.6), corner(3.35, 2.6), corner(3.2, 2.85)];
    let one = Pattern { name: "one sample at (0.2, 0.7)".into(), samples: vec![Vec2::new(0.2, 0.7)] };
    let off = draw_samples(&[tri], 8, 8, &one, &RasterSettings::default());
    let centre = draw_samples(&[tri], 8, 8, &Pattern::centre(), &RasterSettings::default());
    let hits: Vec<(u32, u32)> =
        (0..8).flat_map(|y| (0..8).map(move |x| (x, y))).filter(|&(x, y)| off.covered(x, y) > 0).collect();
    let centre_hits =
        (0..8).flat_map(|y| (0..8).map(move |x| (x, y))).filter(|&(x, y)| centre.covered(x, y) > 0).count();
    Outcome::check(
        hits == vec![(3, 2)] && centre_hits == 0,
        "8×8 image, a triangle (3.05, 2.6), (3.35, 2.6), (3.2, 2.85) in screen pixels",
        "the sample at (0.2, 0.7) covers pixel (3, 2) only; the centre sample covers nothing",
        format!("sample (0.2, 0.7) covers {hits:?}; the centre {centre_hits} pixels"),
        "the shift must be (0.5 − s_x, 0.5 − s_y) pixels, in NDC 2·(0.5 − s)/W and 2·(0.5 − s)/H, times w in clip space",
    )
}

fn the_pixel_is_the_mean_of_its_samples() -> Outcome {
    let (red, blue) = (Vec3::X, Vec3::Z);
    let tris = split(red, Some(blue));
    let samples = draw_samples(&tris, 1, 1, &Pattern::grid(4), &RasterSettings::default());
    let c = samples.resolve(Resolve::Ssaa, Vec3::ZERO, |hit| hit.varyings.color).colour(0, 0);
    let want = Vec3::new(0.25, 0.0, 0.75);
    Outcome::check(
        (c - want).abs().max_element() <= 1e-6 && samples.covered(0, 0) == 16,
        "1×1 image: red left of x = 0.3, blue right of it; 4×4 samples",
        "all 16 samples covered; (4·red + 12·blue)/16 = (0.250, 0.000, 0.750)",
        format!("{} covered; ({:.3}, {:.3}, {:.3})", samples.covered(0, 0), c.x, c.y, c.z),
        "(8.2) the pixel is the mean of its samples: sum the N sample colours and divide by N",
    )
}

fn supersampled_coverage_approaches_the_triangle_area() -> Outcome {
    let size = 32u32;
    let px = [Vec2::new(3.3, 4.1), Vec2::new(29.7, 9.9), Vec2::new(11.2, 27.6)];
    let area = 0.5 * (px[1] - px[0]).perp_dot(px[2] - px[0]).abs();
    let to_ndc = |p: Vec2| p / size as f32 * 2.0 - Vec2::ONE;
    let tri = px.map(|p| v(to_ndc(p).x, to_ndc(p).y, Vec3::ONE));
    let sum = |p: &Pattern| {
        let s = draw_samples(&[tri], size, size, p, &RasterSettings::default());
        let r = s.resolve(Resolve::Ssaa, Vec3::ZERO, |_| Vec3::ONE);
        r.colours.iter().map(|c| c.x as f64).sum::<f64>()
    };
    let (one, sixteen) = (sum(&Pattern::centre()), sum(&Pattern::grid(4)));
    let err = (sixteen - area as f64).abs() / area as f64;
    Outcome::check(
        err <= 0.005,
        format!("a triangle (3.3, 4.1), (29.7, 9.9), (11.2, 27.6) on a 32×32 image, area {area:.2} px²"),
        format!("Σ coverage with 4×4 samples = {area:.2} ± 0.5%"),
        format!("1 sample: {one:.0} pixels; 4×4: {sixteen:.2} ({:.2}% off)", 100.0 * err),
        "the summed mean coverage (8.2) is a Riemann sum of the triangle's area; a large error means samples \
         outside the pixel or counted twice",
    )
}

fn msaa_shades_once_per_pixel_and_triangle() -> Outcome {
    let c = Vec3::ONE;
    let quad = [
        [v(-1.0, -1.0, c), v(1.0, -1.0, c), v(1.0, 1.0, c)],
        [v(-1.0, -1.0, c), v(1.0, 1.0, c), v(-1.0, 1.0, c)],
    ];
    let s = draw_samples(&quad, 16, 16, &Pattern::grid(4), &RasterSettings::default());
    let ssaa = s.resolve(Resolve::Ssaa, Vec3::ZERO, |_| c).total_shades();
    let msaa = s.resolve(Resolve::Msaa, Vec3::ZERO, |_| c).total_shades();
    Outcome::check(
        ssaa == 4096 && msaa == 272,
        "a quad of two triangles filling a 16×16 image, split along the diagonal y = x; 4×4 samples",
        "SSAA 256·16 = 4096 shader runs; MSAA 256 + 16 = 272 (one per pixel, two on the 16 diagonal pixels)",
        format!("SSAA {ssaa}, MSAA {msaa}"),
        "(8.3) MSAA runs the shader once per pixel for each triangle that won one of its samples, and copies the colour",
    )
}

fn msaa_equals_ssaa_for_flat_colours_but_not_for_stripes() -> Outcome {
    let size = super::DEFAULT_SIZE;
    let s = scene::samples(size, &Pattern::rotated_grid());
    let diff = |shade: fn(&crate::antialias::SampleHit) -> Vec3| {
        let a = s.resolve(Resolve::Ssaa, scene::BACKGROUND, shade);
        let b = s.resolve(Resolve::Msaa, scene::BACKGROUND, shade);
        a.colours.iter().zip(&b.colours).map(|(a, b)| (*a - *b).abs().max_element()).fold(0.0, f32::max)
    };
    let (flat, striped) = (diff(scene::flat), diff(scene::striped));
    Outcome::check(
        flat <= 1e-6 && striped > 0.1,
        "Assignment 2's triangles at 140×140, Direct3D's 4 rotated-grid samples",
        "max |SSAA − MSAA| ≤ 1e-6 with flat colours, > 0.1 with diagonal stripes about 2 pixels wide",
        format!("flat {flat:.2e}, stripes {striped:.3}"),
        "with one colour per triangle, shading once per pixel loses nothing (8.3); stripes finer than a pixel need \
         a shade per sample",
    )
}

fn a_depth_per_sample_leaves_no_black_edge() -> Outcome {
    let size = super::DEFAULT_SIZE;
    let pattern = Pattern::grid(2);
    let buffers = scene::samples(size, &pattern);
    let right = buffers.resolve(Resolve::Ssaa, scene::BACKGROUND, scene::flat);
    let wrong = naive::per_pixel_depth(&scene::triangles(size), size, &pattern, |t| scene::COLOURS[t]);
    let ((x, y), k, _, _) = figures::seam(&buffers, &wrong, &right);
    let (g, b) = (scene::COLOURS[0], scene::COLOURS[1]);
    let kf = k as f32;
    let want_right = (g * kf + b * (4.0 - kf)) / 4.0;
    let want_wrong = g * kf / 4.0;
    let (got_right, got_wrong) = (right.colour(x, y), wrong.colour(x, y));
    let ok = k > 0
        && k < 4
        && (got_right - want_right).abs().max_element() <= 1e-5
        && (got_wrong - want_wrong).abs().max_element() <= 1e-5;
    let rgb = |c: Vec3| format!("({:.3}, {:.3}, {:.3})", c.x, c.y, c.z);
    Outcome::check(
        ok,
        format!("Assignment 2 at 140×140, 2×2 samples; pixel ({x}, {y}), where green covers {k} of 4 samples and blue the rest"),
        format!("per sample {} = ({k}·G + {}·B)/4; per pixel {} = {k}·G/4", rgb(want_right), 4 - k, rgb(want_wrong)),
        format!("per sample {}, per pixel {}", rgb(got_right), rgb(got_wrong)),
        "(8.4) keep a depth and a colour for each sample; the blue samples green does not cover must pass their own \
         depth test",
    )
}
