//! The lesson's pictures and numbers: bump against shader displacement (tutor's and course's
//! scale), true displacement, the two silhouettes, a wireframe close-up, the midpoint rule.

use crate::t;
use image::RgbImage;

use super::drawing::{
    draw_outline, limb_rect, midpoint_figure, silhouette_image, style_of, wire_panel, with_lines_below,
    WireExtras, DISPLACED_OUTLINE, ORIGINAL_OUTLINE,
};

use super::shade::{
    displace_tutor, frame, radius, render_mapped, render_phong, subdivide_counting,
    view_units_per_model_unit, HeightScale, Level, Mapped, Mode, AMPLITUDE,
};
use crate::figure::{format_number, heatmap, panels, with_colorbar, with_key, Panel, Swatch};
use crate::framebuffer::{to_rgb8, Framebuffer};
use crate::lesson::{Figure, LessonRun, Number, Picture, TextBlock};
use crate::mesh::Mesh;
use crate::overlay::{Overlay, Style};
use crate::raster::PixelMap;
use crate::subdivide::{edge_sharing, levels_within, weld, Displaced};
use crate::texture::Texture;

use crate::lessons::shown::Shown;

/// Subdivide until about this many triangles, at most [`MAX_LEVELS`] times.
pub const TRIANGLE_BUDGET: usize = 150_000;
/// The most subdivision levels.
pub const MAX_LEVELS: u32 = 6;

/// How two renders differ, in 8-bit steps of the largest channel, over pixels either covers.
struct Difference {
    per_pixel: PixelMap<f32>,
    mean: f64,
    max: f32,
    changed: usize,
    coverage_changed: usize,
}

fn difference(a: &Framebuffer, b: &Framebuffer) -> Difference {
    let (mut sum, mut n, mut max, mut changed, mut coverage_changed) = (0.0, 0usize, 0.0f32, 0, 0);
    let per_pixel = PixelMap::from_fn(a.width, a.height, |x, y| {
        let (ca, cb) = (a.covered(x, y), b.covered(x, y));
        coverage_changed += (ca != cb) as usize;
        if !(ca || cb) {
            return None;
        }
        let (p, q) = (to_rgb8(a.get(x, y)), to_rgb8(b.get(x, y)));
        let d = (0..3).map(|k| (p[k] as i32 - q[k] as i32).unsigned_abs()).max().unwrap_or(0) as f32;
        sum += d as f64;
        n += 1;
        max = max.max(d);
        changed += (d > 0.0) as usize;
        Some(d)
    });
    Difference { per_pixel, mean: sum / n.max(1) as f64, max, changed, coverage_changed }
}

/// Bump | shader displacement | heat map of their difference.
fn shader_figure(
    file: &str,
    title: &str,
    caption: String,
    bump: &Mapped,
    shader: &Mapped,
    numbers: Vec<Number>,
) -> Figure {
    let fb = &bump.framebuffer;
    let d = difference(fb, &shader.framebuffer);
    let range = (0.0, d.max.max(1.0));
    let heat = heatmap(fb.width, fb.height, range, |x, y| d.per_pixel.at(x, y).copied());
    let picture = panels(
        &[
            Panel::rgb(&fb.to_image(), t!("lesson7-figures-shader-figure-1")),
            Panel::rgb(&shader.framebuffer.to_image(), t!("lesson7-figures-shader-figure-2")),
            Panel::new(with_colorbar(&heat, range, "|Δ| (0–255)"), t!("lesson7-figures-shader-figure-3")),
        ],
        3,
    );
    let mut numbers = numbers;
    numbers.extend([
        Number::new(t!("lesson7-figures-shader-figure-4"), format!("{:.2}", d.mean)),
        Number::new(t!("lesson7-figures-shader-figure-5"), d.max),
        Number::new(t!("lesson7-figures-shader-figure-6"), d.changed),
        Number::new(t!("lesson7-figures-shader-figure-7"), d.coverage_changed),
    ]);
    Figure {
        file: file.into(),
        title: title.into(),
        caption,
        tags: vec!["7.1", "7.2", "7.5"],
        numbers,
        picture: Picture::Png(picture),
    }
}

/// The largest move (7.1) over the drawn pixels.
fn max_move(m: &Mapped) -> f32 {
    m.moved.values().copied().fold(0.0, f32::max)
}

/// The level table as text.
fn level_table(rows: &[Level]) -> String {
    // The header's word right-aligned in 5 terminal columns (a Chinese character takes two).
    let level = t!("lesson7-label-level");
    let lead = " ".repeat(5usize.saturating_sub(crate::i18n::columns_of(&level)));
    let mut s = format!(
        "{lead}{level}  {:>9}  {:>9}  {:>9}  {:<22}  {:<28}  {}\n",
        "V", "E", "T", "V = V_prev + E_prev", "E = 2·E_prev + 3·T_prev", "T = 4·T_prev"
    );
    for (k, r) in rows.iter().enumerate() {
        let (v, e, t) = match k {
            0 => (t!("lesson7-figures-level-table-4"), String::new(), String::new()),
            _ => {
                let p = rows[k - 1];
                (
                    format!("{} + {} = {}", p.vertices, p.edges, p.vertices + p.edges),
                    format!("2·{} + 3·{} = {}", p.edges, p.triangles, 2 * p.edges + 3 * p.triangles),
                    format!("4·{} = {}", p.triangles, 4 * p.triangles),
                )
            }
        };
        s.push_str(&format!(
            "{:>5}  {:>9}  {:>9}  {:>9}  {}  {e:<28}  {t}\n",
            r.level,
            r.vertices,
            r.edges,
            r.triangles,
            crate::i18n::pad(&v, 22)
        ));
    }
    s
}

/// The truly displaced sphere (bricks height map, two levels) at `size`×`size`, no overlays:
/// the golden image of `tests/lesson7.rs`.
pub fn golden_image(size: u32) -> crate::Result<RgbImage> {
    let mesh = crate::assets::load_mesh("sphere.obj")?;
    let map = crate::assets::load_texture("bricks_height.png")?;
    let (sub, _) = subdivide_counting(&mesh, 2);
    let displaced = displace_tutor(&sub, &map, AMPLITUDE * radius(&mesh))?;
    Ok(render_phong(&displaced.mesh, &frame((size, size))).to_image())
}

/// Renders everything and builds the figures and numbers.
pub fn run(mesh: &Mesh, map: &Texture, size: (u32, u32)) -> anyhow::Result<LessonRun> {
    let frame = frame(size);
    let r = radius(mesh);
    let kn_model = AMPLITUDE * r;
    let kn_view = kn_model * view_units_per_model_unit(&frame);
    let tutor = HeightScale::Tutor { kn: kn_view };
    let bump = render_mapped(mesh, map, &frame, tutor, Mode::Bump);
    let shader = render_mapped(mesh, map, &frame, tutor, Mode::ShaderDisplacement);
    let course_bump = render_mapped(mesh, map, &frame, HeightScale::Course, Mode::Bump);
    let course_shader = render_mapped(mesh, map, &frame, HeightScale::Course, Mode::ShaderDisplacement);

    let levels = levels_within(mesh.triangles.len(), TRIANGLE_BUDGET, MAX_LEVELS);
    let (subdivided, rows) = subdivide_counting(mesh, levels);
    let Displaced { mesh: displaced_mesh, max_move: max_vertex_move, seam_vertices, .. } =
        displace_tutor(&subdivided, map, kn_model)?;
    let smooth = render_phong(&subdivided, &frame);
    let displaced = render_phong(&displaced_mesh, &frame);
    let original = &bump.framebuffer;
    let groups = weld(&subdivided.positions);
    let closed_before = edge_sharing(mesh, Some(&weld(&mesh.positions)));
    let closed_after = edge_sharing(&displaced_mesh, Some(&groups));

    let (mut gained, mut lost) = (0usize, 0usize);
    for i in 0..original.id.len() {
        match (original.id[i] >= 0, displaced.id[i] >= 0) {
            (false, true) => gained += 1,
            (true, false) => lost += 1,
            _ => {}
        }
    }
    let subdivision_changed = difference(original, &smooth).coverage_changed;
    let tutor_diff = difference(original, &shader.framebuffer);
    let course_diff = difference(&course_bump.framebuffer, &course_shader.framebuffer);
    let name = mesh.path.file_name().map_or(t!("lesson7-label-model"), |n| n.to_string_lossy().into_owned());
    let last = rows.last().copied().expect("level 0 is always there");
    let first = rows[0];

    // The largest move is kn·h_max (n is a unit vector): printed as its factors, the product
    // from the printed digits.
    let kn_shown = Shown::fixed(kn_view, 3);
    let h_max = Shown::fixed(if kn_view > 0.0 { max_move(&shader) / kn_view } else { 0.0 }, 3);
    let moved_shown = Shown::fixed(kn_shown.value * h_max.value, 3);
    let view_scale = Shown::fixed(view_units_per_model_unit(&frame), 2);
    let r_shown = Shown::fixed(r, 3);
    let kn_model_shown = Shown::fixed(AMPLITUDE * r_shown.value, 3);
    let kn_text = t!(
        "lesson7-figures-run-1",
        AMPLITUDE = AMPLITUDE,
        r_shown = r_shown,
        kn_model_shown = kn_model_shown,
        view_scale = view_scale,
        v7 = Shown::fixed(kn_model_shown.value * view_scale.value, 3)
    );
    let mut figures = Vec::new();
    figures.push(shader_figure(
        "lesson7_shader_displacement.png",
        &t!("lesson7-figures-run-2"),
        t!(
            "lesson7-figures-run-3",
            name = name,
            v2 = size.0,
            v3 = size.1,
            v4 = format_number(kn_view),
            shown = kn_shown,
            max = h_max,
            shown2 = moved_shown,
            mean = format!("{:.2}", tutor_diff.mean),
            max2 = tutor_diff.max,
            v10 = format_number(max_move(&shader))
        ),
        &bump,
        &shader,
        vec![
            Number::new(t!("lesson7-figures-run-4"), format_number(kn_view)),
            Number::new(t!("lesson7-figures-run-5"), format_number(max_move(&shader))),
        ],
    ));
    // The course's kn = 0.1 on 0–255 heights: h_max from the largest move, to one decimal.
    let course_h = Shown::fixed(max_move(&course_shader) / 0.1, 1);
    figures.push(shader_figure(
        "lesson7_course_scale.png",
        &t!("lesson7-figures-run-6"),
        t!(
            "lesson7-figures-run-7",
            h = course_h,
            v2 = Shown::fixed(0.1 * course_h.value, 1),
            coverage_changed = course_diff.coverage_changed
        ),
        &course_bump,
        &course_shader,
        vec![Number::new(t!("lesson7-figures-run-8"), format_number(max_move(&course_shader)))],
    ));
    let three = panels(
        &[
            Panel::rgb(&smooth.to_image(), &t!("lesson7-figures-run-9", levels = levels)),
            Panel::rgb(&shader.framebuffer.to_image(), t!("lesson7-figures-run-10")),
            Panel::rgb(&displaced.to_image(), t!("lesson7-figures-run-11")),
        ],
        3,
    );
    figures.push(Figure {
        file: "lesson7_true_displacement.png".into(),
        title: t!("lesson7-figures-run-12"),
        caption: t!(
            "lesson7-figures-run-13",
            name = name,
            levels = levels,
            triangles = first.triangles,
            triangles2 = last.triangles,
            changed = subdivision_changed,
            v6 = format_number(kn_model)
        ),
        tags: vec!["7.3", "7.4", "7.5"],
        numbers: vec![
            Number::new(t!("lesson7-figures-run-14"), levels),
            Number::new(t!("lesson7-figures-run-15"), format!("{} / {}", first.vertices, first.triangles)),
            Number::new(t!("lesson7-figures-run-16"), format!("{} / {}", last.vertices, last.triangles)),
            Number::new(t!("lesson7-figures-run-17"), format_number(max_vertex_move)),
            Number::new(
                t!("lesson7-figures-run-18"),
                format!("{} → {}", original.covered_count(), displaced.covered_count()),
            ),
        ],
        picture: Picture::Png(three),
    });

    let rect = limb_rect(&displaced, (size.0.min(size.1) / 10).clamp(24, 48), 0.5);
    let zoom = (320 / (rect.x1 - rect.x0 + 1)).max(1);
    let mut full = Overlay::from_image(&silhouette_image(original, &displaced, true), 1);
    full.pixel_rect(rect, Style::BBOX);
    let legend = [
        t!("lesson7-figures-run-19", gained = gained, lost = lost),
        t!("lesson7-figures-run-20", v1 = displaced.covered_count() - gained),
        t!("lesson7-figures-run-21"),
        t!("lesson7-figures-run-22", zoom = zoom),
    ];
    let full = with_lines_below(full.into_image(), &legend);
    let mut close = Overlay::zoomed(&silhouette_image(original, &displaced, false), rect, zoom);
    draw_outline(&mut close, original, rect, style_of(ORIGINAL_OUTLINE, 3.0));
    draw_outline(&mut close, &displaced, rect, style_of(DISPLACED_OUTLINE, 3.0));
    figures.push(Figure {
        file: "lesson7_silhouettes.png".into(),
        title: t!("lesson7-figures-run-23"),
        caption: t!(
            "lesson7-figures-run-24",
            gained = gained,
            lost = lost,
            zoom = zoom,
            covered = original.covered_count(),
            after = displaced.covered_count()
        ),
        tags: vec!["7.1", "7.3"],
        numbers: vec![
            Number::new(t!("lesson7-figures-run-25"), gained),
            Number::new(t!("lesson7-figures-run-26"), lost),
            Number::new(t!("lesson7-figures-run-27"), original.covered_count()),
            Number::new(t!("lesson7-figures-run-28"), displaced.covered_count()),
        ],
        picture: Picture::Png(panels(
            &[
                Panel::new(full, t!("lesson7-figures-run-29")),
                Panel::new(close.into_image(), t!("lesson7-figures-run-30", zoom = zoom)),
            ],
            2,
        )),
    });

    let wire_rect = limb_rect(&displaced, (size.0.min(size.1) / 18).clamp(12, 24), 0.7);
    let zoom_w = (300 / (wire_rect.x1 - wire_rect.x0 + 1)).max(1);
    let coarse = WireExtras { coarse: Some((mesh, original)), outline: None };
    let wire = panels(
        &[
            Panel::new(
                wire_panel(original, mesh, &frame, wire_rect, zoom_w, coarse).into_image(),
                t!("lesson7-figures-run-31"),
            ),
            Panel::new(
                wire_panel(&smooth, &subdivided, &frame, wire_rect, zoom_w, coarse).into_image(),
                t!("lesson7-figures-run-32", levels = levels),
            ),
            Panel::new(
                wire_panel(
                    &displaced,
                    &displaced_mesh,
                    &frame,
                    wire_rect,
                    zoom_w,
                    WireExtras { outline: Some(original), ..Default::default() },
                )
                .into_image(),
                t!("lesson7-figures-run-33"),
            ),
        ],
        3,
    );
    let wire = with_key(
        &wire,
        &[
            (Swatch::Line(Style::EDGE), t!("lesson7-figures-run-34").as_str()),
            (Swatch::Line(Style::solid([235, 235, 235, 255], 1.0)), t!("lesson7-figures-run-35").as_str()),
            (Swatch::Line(style_of(ORIGINAL_OUTLINE, 3.0)), t!("lesson7-figures-run-36").as_str()),
        ],
    );
    figures.push(Figure {
        file: "lesson7_wireframe.png".into(),
        title: t!("lesson7-figures-run-37"),
        caption: t!(
            "lesson7-figures-run-38",
            side = wire_rect.x1 - wire_rect.x0 + 1,
            zoom_w = zoom_w,
            levels = levels,
            v5 = 4usize.pow(levels)
        ),
        tags: vec!["7.3", "7.4"],
        numbers: vec![
            Number::new(t!("lesson7-figures-run-39"), 4usize.pow(levels)),
            Number::new(
                t!("lesson7-figures-run-40"),
                format!("x {}–{}, y {}–{}", wire_rect.x0, wire_rect.x1, wire_rect.y0, wire_rect.y1),
            ),
        ],
        picture: Picture::Png(wire),
    });
    figures.push(midpoint_figure());

    let numbers = vec![
        Number::new(
            t!("lesson7-label-model"),
            t!("lesson7-figures-run-41", name = name, vertices = first.vertices, triangles = first.triangles),
        ),
        Number::new(t!("lesson7-figures-run-42"), format!("{}×{}", map.width, map.height)),
        Number::new(t!("lesson7-figures-run-43"), format_number(r)),
        Number::new("kd", t!("lesson7-figures-run-44")),
        Number::new(t!("lesson7-figures-run-45"), kn_text),
        Number::new(t!("lesson7-figures-run-46"), levels),
        Number::new(t!("lesson7-figures-run-47"), format!("{} → {}", first.vertices, last.vertices)),
        Number::new(t!("lesson7-figures-run-48"), format!("{} → {}", first.triangles, last.triangles)),
        Number::new(t!("lesson7-figures-run-49"), seam_vertices),
        Number::new(t!("lesson7-figures-run-50"), format!("{} → {}", closed_before.open, closed_after.open)),
        Number::new(
            t!("lesson7-figures-run-51"),
            t!(
                "lesson7-figures-run-52",
                v1 = format_number(max_vertex_move),
                v2 = format!("{:.1}", 100.0 * max_vertex_move / r)
            ),
        ),
        Number::new(
            t!("lesson7-figures-run-53"),
            format!("{} / {}", format_number(max_move(&shader)), format_number(max_move(&course_shader))),
        ),
        Number::new(t!("lesson7-figures-run-54"), t!("lesson7-figures-run-55", gained = gained, lost = lost)),
        Number::new(
            t!("lesson7-figures-run-56"),
            t!(
                "lesson7-figures-run-57",
                coverage_changed = tutor_diff.coverage_changed,
                coverage_changed2 = course_diff.coverage_changed
            ),
        ),
        Number::new(
            t!("lesson7-figures-run-58"),
            format!("{:.2} / {:.2}", tutor_diff.mean, course_diff.mean),
        ),
    ];
    let blocks = vec![TextBlock { title: t!("lesson7-figures-run-59"), body: level_table(&rows) }];
    Ok(LessonRun { figures, numbers, blocks, ..Default::default() })
}
