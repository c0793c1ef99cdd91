//! The checkpoints of lesson 5 on minification (5.5)–(5.8), `tutor::mipmap`, and on the
//! course's unclamped `getColor`; the other checkpoints are in `checks.rs`.

use crate::t;
use glam::{Vec2, Vec3};

use super::minify;
use super::scene::{self, Lookup};
use crate::lesson::{Checkpoint, Outcome};
use crate::mipmap::{Minify, Mipmap};
use crate::texture::Filter;

/// The checkpoints, in teaching order.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "the_course_get_color_reads_the_next_row_or_outside_the_image",
            about: "lesson5-checks-mipmap-the_course_get_color_reads_the_next_row_or_outside_the_image-about",
            check: the_course_get_color_reads_the_next_row_or_outside_the_image,
        },
        Checkpoint {
            name: "each_mip_level_is_the_mean_of_two_by_two_texels",
            about: "lesson5-checks-mipmap-each_mip_level_is_the_mean_of_two_by_two_texels-about",
            check: each_mip_level_is_the_mean_of_two_by_two_texels,
        },
        Checkpoint {
            name: "a_quad_shrunk_four_times_reads_level_two",
            about: "lesson5-checks-mipmap-a_quad_shrunk_four_times_reads_level_two-about",
            check: a_quad_shrunk_four_times_reads_level_two,
        },
        Checkpoint {
            name: "trilinear_blends_the_two_levels_around_d",
            about: "lesson5-checks-mipmap-trilinear_blends_the_two_levels_around_d-about",
            check: trilinear_blends_the_two_levels_around_d,
        },
        Checkpoint {
            name: "the_level_on_the_ground_plane_matches_the_ray_cast_footprint",
            about: "lesson5-checks-mipmap-the_level_on_the_ground_plane_matches_the_ray_cast_footprint-about",
            check: the_level_on_the_ground_plane_matches_the_ray_cast_footprint,
        },
        Checkpoint {
            name: "trilinear_turns_the_far_checker_grey",
            about: "lesson5-checks-mipmap-trilinear_turns_the_far_checker_grey-about",
            check: trilinear_turns_the_far_checker_grey,
        },
    ]
}

fn the_course_get_color_reads_the_next_row_or_outside_the_image() -> Outcome {
    let (w, h) = (4, 3);
    // uv, the texel the course's read lands on, the one tutor's clamp (5.1) reads.
    let cases: [(Vec2, Option<(i64, i64)>, (i64, i64)); 4] = [
        // col = 4, row = 1: flat index 1·4 + 4 = 8 = texel (0, 2), the next row's first.
        (Vec2::new(1.0, 0.5), Some((0, 2)), (3, 1)),
        // col = (−1.2 as int) = −1, row 1: flat 3 = texel (3, 0), the previous row's last.
        (Vec2::new(-0.3, 0.5), Some((3, 0)), (0, 1)),
        // col = (−0.2 as int) = 0: truncation toward zero hides a small negative u.
        (Vec2::new(-0.05, 0.5), Some((0, 1)), (0, 1)),
        // row = (1.2·3 as int) = 3: flat 3·4 + 2 = 14 ≥ 12, past the buffer.
        (Vec2::new(0.5, -0.2), None, (2, 2)),
    ];
    let texture = scene::texture_from_fn(w, h, |i, j| Vec3::new(i as f32 / 3.0, j as f32 / 2.0, 0.0));
    let mut wrong = Vec::new();
    for (uv, course, clamped) in cases {
        let read = scene::course_get_color_index(uv, w, h);
        let ours = texture.texel_index(uv);
        if read.lands_on != course || ours != clamped {
            wrong.push(t!(
                "lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-1",
                x = uv.x,
                y = uv.y,
                lands_on = format!("{:?}", read.lands_on),
                ours = format!("{:?}", ours)
            ));
        }
    }
    // The figure's lookup reads magenta past the buffer.
    let past = scene::sample(&texture, Vec2::new(0.5, -0.2), Lookup::CourseGetColor);
    if (past - crate::texture::OUT_OF_RANGE.truncate()).abs().max_element() > 1e-6 {
        wrong.push(t!(
            "lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-2",
            past = past
        ));
    }
    Outcome::check(
        wrong.is_empty(),
        t!("lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-3"),
        t!("lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-4"),
        if wrong.is_empty() {
            t!("lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-5")
        } else {
            wrong.join("; ")
        },
        t!("lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-6"),
    )
}

fn each_mip_level_is_the_mean_of_two_by_two_texels() -> Outcome {
    let texture = scene::texture_from_fn(4, 4, |i, j| Vec3::new(i as f32 * 0.25, j as f32 * 0.125, 0.5));
    let mip = Mipmap::new(&texture);
    // Level 1, texel (1, 0): texels (2, 0), (3, 0), (2, 1), (3, 1): red (0.5 + 0.75)/2, green 0.0625.
    let t = mip.levels[1].texel(1, 0);
    let all = mip.levels[2].texel(0, 0);
    let counts = [
        Mipmap::new(&scene::texture_from_fn(1024, 1024, |_, _| Vec3::ZERO)).levels.len(),
        Mipmap::new(&scene::texture_from_fn(5, 3, |_, _| Vec3::ZERO)).levels.len(),
    ];
    let err =
        (t.x - 0.625).abs().max((t.y - 0.0625).abs()).max((all.x - 0.375).abs()).max((all.y - 0.1875).abs());
    Outcome::check(
        err <= 1e-6 && counts == [11, 3] && mip.levels.len() == 3,
        t!("lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-1"),
        t!("lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-2"),
        t!(
            "lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-3",
            x = format!("{:.4}", t.x),
            y = format!("{:.4}", t.y),
            x2 = format!("{:.4}", all.x),
            y2 = format!("{:.4}", all.y),
            v5 = mip.levels.len(),
            v6 = counts[0],
            v7 = counts[1]
        ),
        t!("lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-4"),
    )
}

fn a_quad_shrunk_four_times_reads_level_two() -> Outcome {
    let texture = scene::texture_from_fn(256, 256, |i, j| Vec3::splat(((i + j) % 2) as f32));
    let mip = Mipmap::new(&texture);
    let render = scene::render_quad(&texture, Vec2::ZERO, Vec2::ONE, 64, Lookup::Shared(Filter::Nearest));
    let pass = mip.texture_pass(&render.uv, Minify::Trilinear);
    let (lo, hi) = pass
        .values()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), s| (lo.min(s.level), hi.max(s.level)));
    // Level 2 of a one-texel checker is a uniform 0.5: the trilinear colour too.
    let grey = pass.values().map(|s| (s.colour.x - 0.5).abs()).fold(0.0, f32::max);
    Outcome::check(
        pass.len() == 64 * 64 && (lo - 2.0).abs() <= 0.01 && (hi - 2.0).abs() <= 0.01 && grey <= 1e-3,
        t!("lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-1"),
        t!("lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-2"),
        t!(
            "lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-3",
            v1 = pass.len(),
            lo = format!("{:.4}", lo),
            hi = format!("{:.4}", hi),
            grey = format!("{:.4}", grey)
        ),
        t!("lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-4"),
    )
}

fn trilinear_blends_the_two_levels_around_d() -> Outcome {
    // Columns 0, 1 dark (0), columns 2, 3 light (1): level 1 is [0, 1], level 2 is 0.5.
    let texture = scene::texture_from_fn(4, 4, |i, _| Vec3::splat(if i < 2 { 0.0 } else { 1.0 }));
    let mip = Mipmap::new(&texture);
    let uv = Vec2::new(0.3, 0.5);
    // Level 1 (W = 2): x = 0.3·2 − 0.5 = 0.1, so 0.9·0 + 0.1·1 = 0.1; level 2: 0.5.
    let at = |d: f32| mip.trilinear(uv, d).x;
    let got = [at(1.0), at(1.25), at(2.0)];
    let want = [0.1, 0.75 * 0.1 + 0.25 * 0.5, 0.5];
    let err = got.iter().zip(want).map(|(g, w)| (g - w).abs()).fold(0.0, f32::max);
    Outcome::check(
        err <= 1e-5,
        t!("lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-1"),
        "0.100, 0.200 = 0.75·0.1 + 0.25·0.5, 0.500",
        format!("{:.3}, {:.3}, {:.3}", got[0], got[1], got[2]),
        t!("lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-2"),
    )
}

fn the_level_on_the_ground_plane_matches_the_ray_cast_footprint() -> Outcome {
    let size = minify::PANEL;
    let mip = Mipmap::new(&scene::texture_from_fn(minify::CHECKER_TEXELS, minify::CHECKER_TEXELS, |_, _| {
        Vec3::ONE
    }));
    let pass = mip.texture_pass(&minify::ground_uv(size), Minify::Trilinear);
    let texels = mip.size();
    let (mut worst, mut worst_at, mut compared) = (0f32, (0, 0), 0);
    for x in [13u32, 200, 371] {
        for y in (0..size.1).step_by(7) {
            let Some(s) = pass.at(x, y) else { continue };
            let c = |dx: f32, dy: f32| {
                minify::ray_cast_uv(Vec2::new(x as f32 + 0.5 + dx, y as f32 + 0.5 + dy), size)
            };
            let (Some(here), Some(right), Some(up)) = (c(0.0, 0.0), c(1.0, 0.0), c(0.0, 1.0)) else {
                continue;
            };
            // Where the neighbours are off the plane the render takes the other side's difference.
            if pass.at(x + 1, y).is_none() || pass.at(x, y + 1).is_none() {
                continue;
            }
            let footprint = ((right - here) * texels).length().max(((up - here) * texels).length());
            let exact = footprint.log2().clamp(0.0, (mip.levels.len() - 1) as f32);
            compared += 1;
            if (s.level - exact).abs() > worst {
                (worst, worst_at) = ((s.level - exact).abs(), (x, y));
            }
        }
    }
    Outcome::check(
        compared > 50 && worst <= 0.02,
        t!(
            "lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-1",
            v1 = size.0,
            v2 = size.1,
            compared = compared
        ),
        t!("lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-2"),
        t!(
            "lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-3",
            worst = format!("{:.4}", worst),
            worst_at = format!("{:?}", worst_at)
        ),
        t!("lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-4"),
    )
}

fn trilinear_turns_the_far_checker_grey() -> Outcome {
    let m = minify::minified(minify::PANEL);
    let from = minify::grey_level();
    let (nearest, n) = minify::mean_contrast(&m.passes[0], from);
    let (trilinear, _) = minify::mean_contrast(&m.passes[2], from);
    let half = (minify::LIGHT - minify::DARK) / 2.0;
    Outcome::check(
        n > 1000 && (nearest - half).abs() <= 1e-3 && trilinear <= 1e-3,
        t!(
            "lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-1",
            n = n,
            from = from,
            v3 = 2 * minify::CHECK_TEXELS
        ),
        t!(
            "lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-2",
            half = format!("{:.3}", half),
            v2 = minify::DARK,
            v3 = minify::LIGHT
        ),
        t!(
            "lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-3",
            nearest = format!("{:.4}", nearest),
            trilinear = format!("{:.4}", trilinear)
        ),
        t!("lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-4"),
    )
}
