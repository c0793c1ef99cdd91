//! The checkpoints of lesson 8. Each draws a scene whose coverage is known by hand through
//! `tutor::antialias` and compares with the numbers (8.1)–(8.4) give.

use crate::t;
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
            about: "lesson8-checks-an_edge_pixel_is_covered_by_k_of_its_n_samples-about",
            check: an_edge_pixel_is_covered_by_k_of_its_n_samples,
        },
        Checkpoint {
            name: "a_sample_sees_what_lies_at_its_own_position",
            about: "lesson8-checks-a_sample_sees_what_lies_at_its_own_position-about",
            check: a_sample_sees_what_lies_at_its_own_position,
        },
        Checkpoint {
            name: "the_pixel_is_the_mean_of_its_samples",
            about: "lesson8-checks-the_pixel_is_the_mean_of_its_samples-about",
            check: the_pixel_is_the_mean_of_its_samples,
        },
        Checkpoint {
            name: "supersampled_coverage_approaches_the_triangle_area",
            about: "lesson8-checks-supersampled_coverage_approaches_the_triangle_area-about",
            check: supersampled_coverage_approaches_the_triangle_area,
        },
        Checkpoint {
            name: "msaa_shades_once_per_pixel_and_triangle",
            about: "lesson8-checks-msaa_shades_once_per_pixel_and_triangle-about",
            check: msaa_shades_once_per_pixel_and_triangle,
        },
        Checkpoint {
            name: "msaa_equals_ssaa_for_flat_colours_but_not_for_stripes",
            about: "lesson8-checks-msaa_equals_ssaa_for_flat_colours_but_not_for_stripes-about",
            check: msaa_equals_ssaa_for_flat_colours_but_not_for_stripes,
        },
        Checkpoint {
            name: "a_depth_per_sample_leaves_no_black_edge",
            about: "lesson8-checks-a_depth_per_sample_leaves_no_black_edge-about",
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
        t!("lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-1"),
        t!("lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-2"),
        format!("{got:?}"),
        t!("lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-3"),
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
        t!("lesson8-checks-a-sample-sees-what-lies-at-its-own-position-1"),
        t!("lesson8-checks-a-sample-sees-what-lies-at-its-own-position-2"),
        t!(
            "lesson8-checks-a-sample-sees-what-lies-at-its-own-position-3",
            hits = format!("{:?}", hits),
            centre_hits = centre_hits
        ),
        t!("lesson8-checks-a-sample-sees-what-lies-at-its-own-position-4"),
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
        t!("lesson8-checks-the-pixel-is-the-mean-of-its-samples-1"),
        t!("lesson8-checks-the-pixel-is-the-mean-of-its-samples-2"),
        t!(
            "lesson8-checks-the-pixel-is-the-mean-of-its-samples-3",
            v1 = samples.covered(0, 0),
            x = format!("{:.3}", c.x),
            y = format!("{:.3}", c.y),
            z = format!("{:.3}", c.z)
        ),
        t!("lesson8-checks-the-pixel-is-the-mean-of-its-samples-4"),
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
        t!(
            "lesson8-checks-supersampled-coverage-approaches-the-triangle-area-1",
            area = format!("{:.2}", area)
        ),
        t!(
            "lesson8-checks-supersampled-coverage-approaches-the-triangle-area-2",
            area = format!("{:.2}", area)
        ),
        t!(
            "lesson8-checks-supersampled-coverage-approaches-the-triangle-area-3",
            one = format!("{:.0}", one),
            sixteen = format!("{:.2}", sixteen),
            v3 = format!("{:.2}", 100.0 * err)
        ),
        t!("lesson8-checks-supersampled-coverage-approaches-the-triangle-area-4"),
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
        t!("lesson8-checks-msaa-shades-once-per-pixel-and-triangle-1"),
        t!("lesson8-checks-msaa-shades-once-per-pixel-and-triangle-2"),
        t!("lesson8-checks-msaa-shades-once-per-pixel-and-triangle-3", ssaa = ssaa, msaa = msaa),
        t!("lesson8-checks-msaa-shades-once-per-pixel-and-triangle-4"),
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
        t!("lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-1"),
        t!("lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-2"),
        t!(
            "lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-3",
            flat = format!("{:.2e}", flat),
            striped = format!("{:.3}", striped)
        ),
        t!("lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-4"),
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
        t!("lesson8-checks-a-depth-per-sample-leaves-no-black-edge-1", x = x, y = y, k = k),
        t!(
            "lesson8-checks-a-depth-per-sample-leaves-no-black-edge-2",
            v1 = rgb(want_right),
            k = k,
            v3 = 4 - k,
            v4 = rgb(want_wrong)
        ),
        t!(
            "lesson8-checks-a-depth-per-sample-leaves-no-black-edge-3",
            v1 = rgb(got_right),
            v2 = rgb(got_wrong)
        ),
        t!("lesson8-checks-a-depth-per-sample-leaves-no-black-edge-4"),
    )
}
