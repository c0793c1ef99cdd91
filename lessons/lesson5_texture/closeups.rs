//! Figures 3 to 5, on a flat quad that fills the image: nearest against bilinear where texels
//! are larger than pixels, uv outside [0, 1] clamped to the edge, and the v flip.

use crate::t;
use glam::{Vec2, Vec3};

use super::figures::place_label;
use super::scene::{self, Look, Lookup, Render};
use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel};
use crate::lesson::{Figure, Number, Picture};
use crate::mesh::Mesh;
use crate::overlay::{Anchor, Overlay, Style};
use crate::texture::{Filter, Texture, OUT_OF_RANGE};

/// Texels across the close-up of figure 3.
const CLOSEUP_TEXELS: u32 = 8;
/// Pixels per texel in the close-up: odd, so a pixel centre falls exactly on each texel centre.
const PIXELS_PER_TEXEL: u32 = 7;
/// Output pixels per rendered pixel when the close-up is shown.
const SHOW_ZOOM: u32 = 7;

/// The `n`×`n` block of texels with the most contrast (sum of neighbour differences), as its
/// top-left texel (column, row from the top).
fn busiest_block(texture: &Texture, n: u32) -> (u32, u32) {
    let (w, h) = (texture.width, texture.height);
    let c = |i: u32, j: u32| texture.texel(i as i64, j as i64).truncate();
    // A summed-area table of each texel's difference to its right and lower neighbours.
    let mut sat = vec![0f64; ((w + 1) * (h + 1)) as usize];
    for j in 0..h {
        for i in 0..w {
            let here = c(i, j);
            let d = (c((i + 1).min(w - 1), j) - here).abs() + (c(i, (j + 1).min(h - 1)) - here).abs();
            let k = |i: u32, j: u32| (j * (w + 1) + i) as usize;
            sat[k(i + 1, j + 1)] =
                (d.x + d.y + d.z) as f64 + sat[k(i, j + 1)] + sat[k(i + 1, j)] - sat[k(i, j)];
        }
    }
    let k = |i: u32, j: u32| (j * (w + 1) + i) as usize;
    // Keep the block clear of the last row and column, whose neighbour difference is 0.
    let (mut best, mut at) = (-1.0, (0, 0));
    for j in 0..=h.saturating_sub(n + 1) {
        for i in 0..=w.saturating_sub(n + 1) {
            let s = sat[k(i + n, j + n)] - sat[k(i, j + n)] - sat[k(i + n, j)] + sat[k(i, j)];
            if s > best + 1e-9 {
                (best, at) = (s, (i, j));
            }
        }
    }
    at
}

/// Figure 3: nearest and bilinear on a close-up where each texel covers 7×7 pixels, and their
/// difference, which vanishes at texel centres.
pub fn filters(texture: &Texture) -> Figure {
    let n = CLOSEUP_TEXELS.min(texture.width).min(texture.height);
    let (i0, j0) = busiest_block(texture, n);
    let (w, h) = (texture.width as f32, texture.height as f32);
    // Rows j0 … j0 + n − 1 from the top are v from 1 − (j0 + n)/H up to 1 − j0/H (5.2).
    let uv_min = Vec2::new(i0 as f32 / w, 1.0 - (j0 + n) as f32 / h);
    let uv_max = Vec2::new((i0 + n) as f32 / w, 1.0 - j0 as f32 / h);
    let side = n * PIXELS_PER_TEXEL;
    let nearest = scene::render_quad(texture, uv_min, uv_max, side, Lookup::Shared(Filter::Nearest));
    let bilinear = scene::render_quad(texture, uv_min, uv_max, side, Lookup::Shared(Filter::Bilinear));
    let k = PIXELS_PER_TEXEL as f32;
    // The texel centres in the render's screen coordinates (y up).
    let centres: Vec<(u32, u32, Vec2)> = (0..n)
        .flat_map(|a| (0..n).map(move |b| (a, b)))
        .map(|(a, b)| (a, b, Vec2::new((a as f32 + 0.5) * k, (n as f32 - b as f32 - 0.5) * k)))
        .collect();
    let diff = |x: u32, y: u32| {
        let (a, b) = (nearest.framebuffer.get(x, y), bilinear.framebuffer.get(x, y));
        (a - b).abs().max_element()
    };
    let mut max_all = 0f32;
    for y in 0..side {
        for x in 0..side {
            max_all = max_all.max(diff(x, y));
        }
    }
    let max_at_centres = centres.iter().map(|&(_, _, c)| diff(c.x as u32, c.y as u32)).fold(0f32, f32::max);
    let show = |render: &Render| {
        let mut o = Overlay::from_framebuffer(&render.framebuffer, SHOW_ZOOM);
        o.pixel_grid(Style::GRID);
        for &(_, _, c) in &centres {
            o.ring(c, 5.0, Style::solid([255, 255, 255, 230], 1.5));
        }
        o.into_image()
    };
    let range = (0.0, max_all.max(1.0 / 255.0));
    let heat = heatmap(side, side, range, |x, y| Some(diff(x, y)));
    let mut o = Overlay::from_image(&heat, SHOW_ZOOM);
    o.pixel_grid(Style::GRID);
    for &(_, _, c) in &centres {
        o.ring(c, 5.0, Style::solid([255, 255, 255, 230], 1.5));
    }
    let heat = image::DynamicImage::ImageRgba8(o.into_image()).to_rgb8();
    let picture = panels(
        &[
            Panel::new(show(&nearest), t!("lesson5-closeups-filters-1")),
            Panel::new(show(&bilinear), t!("lesson5-closeups-filters-2")),
            Panel::new(
                with_colorbar(&heat, range, &t!("lesson5-closeups-filters-3")),
                t!("lesson5-closeups-filters-4"),
            ),
        ],
        3,
    );
    Figure {
        file: "lesson5_nearest_vs_bilinear.png".into(),
        title: t!("lesson5-closeups-filters-5"),
        caption: t!(
            "lesson5-closeups-filters-6",
            side = side,
            i0 = i0,
            v4 = i0 + n - 1,
            j0 = j0,
            v6 = j0 + n - 1,
            n = n,
            SHOW_ZOOM = SHOW_ZOOM,
            v10 = format_number(max_at_centres),
            v11 = format_number(max_all)
        ),
        tags: vec!["5.1", "5.3"],
        numbers: vec![
            Number::new(
                t!("lesson5-closeups-filters-7"),
                t!("lesson5-closeups-filters-8", i0 = i0, v2 = i0 + n - 1, j0 = j0, v4 = j0 + n - 1),
            ),
            Number::new(t!("lesson5-closeups-filters-9"), PIXELS_PER_TEXEL),
            Number::new(t!("lesson5-closeups-filters-10"), format!("{max_at_centres:.2e}")),
            Number::new(t!("lesson5-closeups-filters-11"), format_number(max_all)),
        ],
        picture: Picture::Png(picture),
    }
}

/// A small texture whose 64 texels all differ, so each edge texel's stripe can be told apart.
fn distinct_texels() -> Texture {
    scene::texture_from_fn(8, 8, |i, j| {
        let hue = ((i + 8 * j) as f32 * 0.618_034).fract();
        let shade = if (i + j) % 2 == 0 { 0.95 } else { 0.7 };
        hue_to_rgb(hue) * shade
    })
}

/// A saturated colour of `hue` in [0, 1).
fn hue_to_rgb(hue: f32) -> Vec3 {
    let f = |k: f32| {
        let x = (k + hue * 6.0) % 6.0;
        1.0 - 0.75 * (x.min(4.0 - x).clamp(0.0, 1.0))
    };
    Vec3::new(f(5.0), f(3.0), f(1.0))
}

/// The quad with uv from −0.5 to 1.5 over `texture` read by `lookup`, with [0, 1]² outlined
/// and, when clamping, the regions outside named by the texel they repeat.
fn clamp_panel(texture: &Texture, side: u32, lookup: Lookup) -> (image::RgbaImage, Render) {
    let render = scene::render_quad(texture, Vec2::splat(-0.5), Vec2::splat(1.5), side, lookup);
    let mut o = Overlay::from_framebuffer(&render.framebuffer, 1);
    o.text_size = 14.0;
    let s = side as f32;
    // uv → screen: the quad spans uv −0.5 … 1.5 over 0 … side.
    let at = |u: f32, v: f32| Vec2::new((u + 0.5) / 2.0 * s, (v + 0.5) / 2.0 * s);
    let square = [at(0.0, 0.0), at(1.0, 0.0), at(1.0, 1.0), at(0.0, 1.0)];
    o.polygon(&square, Style::solid([0, 0, 0, 200], 5.0), None);
    o.polygon(&square, Style { rgba: [255, 255, 255, 255], width: 2.5, dashed: true }, None);
    let (lw, lh) = (texture.width - 1, texture.height - 1);
    o.label(at(0.0, 1.0), &t!("lesson5-closeups-clamp-panel-1"), Anchor::AboveRight);
    if lookup == Lookup::NearestRepeat {
        for (u, v) in [(-0.25, 0.5), (1.25, 0.5), (0.5, 1.25), (0.5, -0.25)] {
            o.label(at(u, v), &t!("lesson5-closeups-clamp-panel-2"), Anchor::Centre);
        }
        return (o.into_image(), render);
    }
    if lookup == Lookup::CourseGetColor {
        let regions: [(Vec2, Vec<String>); 4] = [
            (
                at(-0.25, 0.5),
                vec![t!("lesson5-closeups-clamp-panel-3"), t!("lesson5-closeups-clamp-panel-4")],
            ),
            (at(1.25, 0.5), vec![t!("lesson5-closeups-clamp-panel-5"), t!("lesson5-closeups-clamp-panel-6")]),
            (at(0.5, 1.25), vec![t!("lesson5-closeups-clamp-panel-7"), t!("lesson5-closeups-clamp-panel-8")]),
            (at(0.5, -0.09), vec![t!("lesson5-closeups-clamp-panel-9")]),
        ];
        for (p, lines) in &regions {
            let lines: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            centred_lines(&mut o, *p, &lines);
        }
        let legend = [t!("lesson5-closeups-clamp-panel-10"), t!("lesson5-closeups-clamp-panel-11")];
        let (_, th) = crate::text::measure(&legend[0], o.text_size);
        for (k, line) in legend.iter().enumerate() {
            o.text_box(8.0, s - (2 - k) as f32 * (th + 8.0) - 4.0, line, [255, 150, 255, 255]);
        }
        return (o.into_image(), render);
    }
    let regions: [(Vec2, [String; 2]); 8] = [
        (at(-0.25, 0.5), ["u < 0:".into(), t!("lesson5-closeups-clamp-panel-12")]),
        (at(1.25, 0.5), ["u > 1:".into(), t!("lesson5-closeups-clamp-panel-13", lw = lw)]),
        (at(0.5, 1.25), ["v > 1:".into(), t!("lesson5-closeups-clamp-panel-14")]),
        (at(0.5, -0.25), ["v < 0:".into(), t!("lesson5-closeups-clamp-panel-15", lh = lh)]),
        (at(-0.25, 1.25), [t!("lesson5-label-corner"), t!("lesson5-closeups-clamp-panel-16")]),
        (at(1.25, 1.25), [t!("lesson5-label-corner"), t!("lesson5-closeups-clamp-panel-17", lw = lw)]),
        (at(-0.25, -0.25), [t!("lesson5-label-corner"), t!("lesson5-closeups-clamp-panel-18", lh = lh)]),
        (
            at(1.25, -0.25),
            [t!("lesson5-label-corner"), t!("lesson5-closeups-clamp-panel-19", lw = lw, lh = lh)],
        ),
    ];
    for (p, lines) in &regions {
        centred_lines(&mut o, *p, lines);
    }
    (o.into_image(), render)
}

/// Lines of text centred on screen point `p`, each on its own box.
fn centred_lines(o: &mut Overlay, p: Vec2, lines: &[String]) {
    let (x, y) = o.to_canvas(p);
    let line_h = crate::text::measure("Ag", o.text_size).1 + 6.0;
    let top = y - line_h * lines.len() as f32 / 2.0;
    for (k, line) in lines.iter().enumerate() {
        let w = crate::text::measure(line, o.text_size).0;
        o.text_box(x - w / 2.0, top + k as f32 * line_h, line, [255, 255, 255, 255]);
    }
}

/// Figure 4: uv from −0.5 to 1.5 on a quad, clamped to the edge (5.1), on a texture of 64
/// distinct texels, beside "repeat" for comparison; and the run's texture clamped.
pub fn clamp(texture: &Texture) -> Figure {
    // 416 px for uv −0.5 … 1.5: the 8 texels of [0, 1] are 26 px each, so texel borders fall on
    // pixel borders and never exactly on a pixel centre (where rounding would make them ragged).
    let side = 416;
    let small = distinct_texels();
    let (clamped, _) = clamp_panel(&small, side, Lookup::Shared(Filter::Nearest));
    let (repeated, _) = clamp_panel(&small, side, Lookup::NearestRepeat);
    let (course, render) = clamp_panel(&small, side, Lookup::CourseGetColor);
    let raw = |u: f32, n: u32| (u * n as f32).floor() as i64;
    // Spot's most negative u on its 1024×1024 texture, at mid height.
    let spot = scene::course_get_color_index(Vec2::new(-0.052, 0.5), 1024, 1024);
    let outside = render
        .framebuffer
        .color
        .iter()
        .filter(|c| (**c - OUT_OF_RANGE.truncate()).abs().max_element() < 1e-6)
        .count();
    let finite = render.framebuffer.color.iter().all(|c| c.is_finite());
    let picture = panels(
        &[
            Panel::new(clamped, t!("lesson5-closeups-clamp-1")),
            Panel::new(repeated, t!("lesson5-closeups-clamp-2")),
            Panel::new(course, t!("lesson5-closeups-clamp-3")),
        ],
        3,
    );
    Figure {
        file: "lesson5_clamp.png".into(),
        title: t!("lesson5-closeups-clamp-4"),
        caption: t!(
            "lesson5-closeups-clamp-5",
            v1 = raw(-0.5, small.width),
            v2 = raw(1.5, small.width),
            width = small.width,
            outside = outside,
            v5 = spot.col_row.0
        ),
        tags: vec!["5.1"],
        numbers: vec![
            Number::new(
                t!("lesson5-closeups-clamp-6"),
                t!(
                    "lesson5-closeups-clamp-7",
                    v1 = raw(-0.5, texture.width),
                    v2 = texture.texel_index(Vec2::new(-0.5, 0.5)).0
                ),
            ),
            Number::new(
                t!("lesson5-closeups-clamp-8"),
                t!(
                    "lesson5-closeups-clamp-9",
                    v1 = raw(1.5, texture.width),
                    v2 = texture.texel_index(Vec2::new(1.5, 0.5)).0
                ),
            ),
            Number::new(t!("lesson5-closeups-clamp-10"), finite),
            Number::new(t!("lesson5-closeups-clamp-11"), outside),
            Number::new(
                t!("lesson5-closeups-clamp-12"),
                t!(
                    "lesson5-closeups-clamp-13",
                    v1 = spot.col_row.0,
                    v2 = spot.col_row.1,
                    flat = spot.flat,
                    v4 = format!("{:?}", spot.lands_on.unwrap_or((-1, -1)))
                ),
            ),
        ],
        picture: Picture::Png(picture),
    }
}

/// The bounding box (screen, y up) and centre of the pixels that are clearly blue.
fn blue_region(render: &Render) -> Option<(Vec2, Vec2)> {
    let fb = &render.framebuffer;
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    for y in 0..fb.height {
        for x in 0..fb.width {
            let c = fb.get(x, y);
            if c.z > 0.6 && c.x < 0.4 && c.y < 0.5 {
                lo = lo.min(Vec2::new(x as f32, y as f32));
                hi = hi.max(Vec2::new(x as f32 + 1.0, y as f32 + 1.0));
            }
        }
    }
    lo.is_finite().then_some((lo, hi))
}

/// The checker quad by `lookup`, with the blue square and the uv corners labelled.
fn checker_panel(checker: &Texture, side: u32, lookup: Lookup) -> (image::RgbaImage, Option<Vec2>) {
    let render = scene::render_quad(checker, Vec2::ZERO, Vec2::ONE, side, lookup);
    let mut o = Overlay::from_framebuffer(&render.framebuffer, 1);
    let s = side as f32;
    let centre = Vec2::splat(s / 2.0);
    let blue = blue_region(&render);
    if let Some((lo, hi)) = blue {
        o.polygon(
            &[lo, Vec2::new(hi.x, lo.y), hi, Vec2::new(lo.x, hi.y)],
            Style::solid([255, 210, 60, 255], 3.0),
            None,
        );
        let text = if lookup == Lookup::NearestWithoutVFlip {
            t!("lesson5-closeups-checker-panel-1")
        } else {
            t!("lesson5-closeups-checker-panel-2")
        };
        place_label(
            &mut o,
            Vec2::new(hi.x, (lo.y + hi.y) / 2.0),
            Vec2::new(lo.x, (lo.y + hi.y) / 2.0),
            &[&text],
        );
    }
    let corner = |u: f32, v: f32, text: &str, o: &mut Overlay| {
        let p = Vec2::new(u * s, v * s);
        // Inside the image, a little toward the centre.
        let inside = p + (centre - p).normalize() * 40.0;
        place_label(o, inside, p, &[text]);
    };
    corner(0.0, 1.0, &t!("lesson5-closeups-checker-panel-3"), &mut o);
    corner(1.0, 1.0, &t!("lesson5-closeups-checker-panel-4"), &mut o);
    corner(1.0, 0.0, &t!("lesson5-closeups-checker-panel-5"), &mut o);
    if lookup == Lookup::NearestWithoutVFlip {
        corner(0.0, 0.0, &t!("lesson5-closeups-checker-panel-6"), &mut o);
    }
    (o.into_image(), blue.map(|(lo, hi)| (lo + hi) / 2.0))
}

/// Figure 5: with and without the v flip (5.2), on the checker quad and on the model.
pub fn v_flip(mesh: &Mesh, texture: &Texture, checker: &Texture, size: (u32, u32)) -> Figure {
    let side = size.0.min(size.1).max(320);
    let (right_quad, blue_right) = checker_panel(checker, side, Lookup::Shared(Filter::Nearest));
    let (wrong_quad, blue_wrong) = checker_panel(checker, side, Lookup::NearestWithoutVFlip);
    let m = scene::model_matrices(mesh, size);
    // Unlit, so that only the lookup differs between the two.
    let right = scene::render(mesh, &m, size, texture, Look::TextureOnly, Lookup::Shared(Filter::Nearest));
    let wrong = scene::render(mesh, &m, size, texture, Look::TextureOnly, Lookup::NearestWithoutVFlip);
    let picture = panels(
        &[
            Panel::new(right_quad, t!("lesson5-closeups-v-flip-1")),
            Panel::new(wrong_quad, t!("lesson5-closeups-v-flip-2")),
            Panel::rgb(&right.framebuffer.to_image(), t!("lesson5-closeups-v-flip-3")),
            Panel::rgb(&wrong.framebuffer.to_image(), t!("lesson5-closeups-v-flip-4")),
        ],
        2,
    );
    let centre = |c: Option<Vec2>| {
        c.map_or(t!("lesson5-closeups-v-flip-5"), |c| {
            t!("lesson5-closeups-v-flip-6", x = format!("{:.0}", c.x), y = format!("{:.0}", c.y), side = side)
        })
    };
    Figure {
        file: "lesson5_v_flip.png".into(),
        title: t!("lesson5-closeups-v-flip-7"),
        caption: t!("lesson5-closeups-v-flip-8").into(),
        tags: vec!["5.2", "5.1"],
        numbers: vec![
            Number::new(t!("lesson5-closeups-v-flip-9"), centre(blue_right)),
            Number::new(t!("lesson5-closeups-v-flip-10"), centre(blue_wrong)),
        ],
        picture: Picture::Png(picture),
    }
}
