//! The lesson's pictures and numbers: bump against shader displacement (tutor's and course's
//! scale), true displacement, the two silhouettes, a wireframe close-up, the midpoint rule.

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
            Panel::rgb(&fb.to_image(), "bump: n' at p"),
            Panel::rgb(&shader.framebuffer.to_image(), "displacement shader: n' at p' (7.1)"),
            Panel::new(with_colorbar(&heat, range, "|Δ| (0–255)"), "|bump − displacement|"),
        ],
        3,
    );
    let mut numbers = numbers;
    numbers.extend([
        Number::new("mean |bump − displacement| over covered pixels (0–255)", format!("{:.2}", d.mean)),
        Number::new("max |bump − displacement| (0–255)", d.max),
        Number::new("pixels whose colour changed", d.changed),
        Number::new("pixels whose coverage changed", d.coverage_changed),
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
    let mut s = format!(
        "{:>5}  {:>9}  {:>9}  {:>9}  {:<22}  {:<28}  {}\n",
        "level", "V", "E", "T", "V = V_prev + E_prev", "E = 2·E_prev + 3·T_prev", "T = 4·T_prev"
    );
    for (k, r) in rows.iter().enumerate() {
        let (v, e, t) = match k {
            0 => ("(as loaded)".to_string(), String::new(), String::new()),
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
            "{:>5}  {:>9}  {:>9}  {:>9}  {v:<22}  {e:<28}  {t}\n",
            r.level, r.vertices, r.edges, r.triangles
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
    let name = mesh.path.file_name().map_or("model".into(), |n| n.to_string_lossy().into_owned());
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
    let kn_text = format!(
        "kn = {AMPLITUDE}·R = {AMPLITUDE}·{r_shown} = {kn_model_shown} model units = {kn_model_shown}·{view_scale} = {} \
         view units ({view_scale} view units per model unit: the model matrix's scale)",
        Shown::fixed(kn_model_shown.value * view_scale.value, 3)
    );
    let mut figures = Vec::new();
    figures.push(shader_figure(
        "lesson7_shader_displacement.png",
        "Bump against displacement in the shader, the tutor's scale: same outline, slightly different light",
        format!(
            "{name}, {}×{}. Left: Blinn-Phong with the bump normal at the interpolated point p. Middle: the same \
             normal at p' = p + kn·n·h (7.1) (7.2), kn = {} view units (8 % of the radius, see the key numbers), so \
             points move by up to kn·h_max = {}·{} = {}, h_max being the largest height the drawn pixels read. \
             Right: the difference of the 8-bit colours, mean {:.2} and at most {}/255: rounding noise, \
             and the bevels' highlights, where the moved p changed l, v and r² the most. A move of {} next to \
             lights about 40 units away barely changes the light. The outline is identical, pixel for pixel: the \
             rasterizer had decided coverage before the shader ran.",
            size.0, size.1, format_number(kn_view), kn_shown, h_max, moved_shown, tutor_diff.mean, tutor_diff.max,
            format_number(max_move(&shader))
        ),
        &bump,
        &shader,
        vec![
            Number::new("kn (view units)", format_number(kn_view)),
            Number::new("largest move of the shading point (view units)", format_number(max_move(&shader))),
        ],
    ));
    // The course's kn = 0.1 on 0–255 heights: h_max from the largest move, to one decimal.
    let course_h = Shown::fixed(max_move(&course_shader) / 0.1, 1);
    figures.push(shader_figure(
        "lesson7_course_scale.png",
        "The same with the course's constants: h on 0–255, kn = 0.1 — huge moves, still the same outline",
        format!(
            "GAMES101's displacement shader as the assignment has it: h = |RGB| of the nearest texel on the \
             0–255 scale (up to 441), kn = 0.1, kh = 0.2, the course's tangent frame (6.4). The shading point \
             moves by up to kn·h_max = 0.1·{} = {} view units (h_max, the largest |RGB| the drawn pixels read) — \
             the camera is only 10 away. High points (the brick faces of the \
             default map, h ≈ 350) jump past the camera and the lights' depth, are lit from behind and go \
             dark; low ones (the mortar, h ≈ 70) keep some light. The coverage still changes in {} pixels: \
             moving p in the shader moves no pixel.",
            course_h,
            Shown::fixed(0.1 * course_h.value, 1),
            course_diff.coverage_changed
        ),
        &course_bump,
        &course_shader,
        vec![Number::new(
            "largest move of the shading point (view units)",
            format_number(max_move(&course_shader)),
        )],
    ));
    let three = panels(
        &[
            Panel::rgb(&smooth.to_image(), &format!("subdivided ×{levels}, not moved")),
            Panel::rgb(&shader.framebuffer.to_image(), "displacement shader (7.1)"),
            Panel::rgb(&displaced.to_image(), "true displacement (7.3)"),
        ],
        3,
    );
    figures.push(Figure {
        file: "lesson7_true_displacement.png".into(),
        title: "True displacement: the subdivided mesh with its vertices moved — now the outline changes".into(),
        caption: format!(
            "Left: {name} subdivided {levels} times by the midpoint rule (7.4), {} → {} triangles, not yet moved: \
             it looks like the original, since midpoints lie on the flat triangles ({} pixels of coverage \
             differ from the original). Middle: the shader-only displacement of figure 1. Right: every vertex \
             moved by kn·h(uv) along its normal (7.3), kn = {} model units, normals recomputed from the moved \
             faces: the outline follows the heights — on the default bricks, the mortar notches it and the \
             bricks stand out.",
            first.triangles,
            last.triangles,
            subdivision_changed,
            format_number(kn_model)
        ),
        tags: vec!["7.3", "7.4", "7.5"],
        numbers: vec![
            Number::new("subdivision levels", levels),
            Number::new("vertices / triangles before", format!("{} / {}", first.vertices, first.triangles)),
            Number::new("vertices / triangles after", format!("{} / {}", last.vertices, last.triangles)),
            Number::new("largest vertex move (model units)", format_number(max_vertex_move)),
            Number::new("covered pixels: original → displaced", format!("{} → {}", original.covered_count(), displaced.covered_count())),
        ],
        picture: Picture::Png(three),
    });

    let rect = limb_rect(&displaced, (size.0.min(size.1) / 10).clamp(24, 48), 0.5);
    let zoom = (320 / (rect.x1 - rect.x0 + 1)).max(1);
    let mut full = Overlay::from_image(&silhouette_image(original, &displaced, true), 1);
    full.pixel_rect(rect, Style::BBOX);
    let legend = [
        format!("green: gained {gained} px   magenta: lost {lost} px"),
        format!(
            "grey: covered by both ({} px), the displaced render dimmed",
            displaced.covered_count() - gained
        ),
        "cyan: original outline   yellow: displaced outline".to_string(),
        format!("dashed orange: the region shown ×{zoom} on the right"),
    ];
    let full = with_lines_below(full.into_image(), &legend);
    let mut close = Overlay::zoomed(&silhouette_image(original, &displaced, false), rect, zoom);
    draw_outline(&mut close, original, rect, style_of(ORIGINAL_OUTLINE, 3.0));
    draw_outline(&mut close, &displaced, rect, style_of(DISPLACED_OUTLINE, 3.0));
    figures.push(Figure {
        file: "lesson7_silhouettes.png".into(),
        title: "The two silhouettes: original coverage against truly displaced coverage".into(),
        caption: format!(
            "From the id buffers of the two renders. Grey: covered by both (the displaced render, dimmed). Green: \
             pixels true displacement gained, {gained}; magenta: pixels it lost, {lost}. Cyan is the outline of \
             the original coverage (which the displacement shader keeps exactly), yellow that of the displaced \
             mesh. Right: the dashed box, ×{zoom}. Covered pixels: {covered} originally, + {gained} gained − {lost} lost \
             = {after} after. The heights are all ≥ 0 here, so the surface only grows; the yellow line dips where h \
             is low (the mortar of the default bricks).",
            covered = original.covered_count(),
            after = displaced.covered_count()
        ),
        tags: vec!["7.1", "7.3"],
        numbers: vec![
            Number::new("pixels gained", gained),
            Number::new("pixels lost", lost),
            Number::new("pixels covered, original", original.covered_count()),
            Number::new("pixels covered, displaced", displaced.covered_count()),
        ],
        picture: Picture::Png(panels(
            &[Panel::new(full, "coverage: both, gained, lost"), Panel::new(close.into_image(), format!("close-up ×{zoom}"))],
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
                "the asset's triangles (level 0)",
            ),
            Panel::new(
                wire_panel(&smooth, &subdivided, &frame, wire_rect, zoom_w, coarse).into_image(),
                format!("subdivided, level {levels}"),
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
                "vertices moved (7.3)",
            ),
        ],
        3,
    );
    let wire = with_key(
        &wire,
        &[
            (Swatch::Line(Style::EDGE), "the asset's triangles, dots: their vertices"),
            (Swatch::Line(Style::solid([235, 235, 235, 255], 1.0)), "the subdivided triangles"),
            (Swatch::Line(style_of(ORIGINAL_OUTLINE, 3.0)), "the original outline"),
        ],
    );
    figures.push(Figure {
        file: "lesson7_wireframe.png".into(),
        title: "Close-up at the outline: the triangles before and after subdivision and displacement".into(),
        caption: format!(
            "A {side}×{side}-pixel box at the right edge of the outline, ×{zoom_w}, with the edges of the \
             triangles that won a pixel. Left: the asset's own triangles (yellow, with their vertices) — far \
             too coarse to carry the height map. Middle: after {levels} levels, {}× as many (white), inside the \
             same yellow triangles: the same flat shape. Right: the same vertices moved along their normals \
             (7.3); the cyan line is the original outline, which the moved surface now reaches past.",
            4usize.pow(levels),
            side = wire_rect.x1 - wire_rect.x0 + 1
        ),
        tags: vec!["7.3", "7.4"],
        numbers: vec![
            Number::new("triangles per original triangle", 4usize.pow(levels)),
            Number::new("box (screen pixels)", format!("x {}–{}, y {}–{}", wire_rect.x0, wire_rect.x1, wire_rect.y0, wire_rect.y1)),
        ],
        picture: Picture::Png(wire),
    });
    figures.push(midpoint_figure());

    let numbers = vec![
        Number::new("model", format!("{name}: {} vertices, {} triangles", first.vertices, first.triangles)),
        Number::new("height map", format!("{}×{}", map.width, map.height)),
        Number::new("radius R (model units)", format_number(r)),
        Number::new("kd", "the course's vertex colour (148, 121, 92)/255 — its displacement shader reads no colour texture, so --texture is not used"),
        Number::new("kn, tutor's scale (7.5)", kn_text),
        Number::new("subdivision levels", levels),
        Number::new("vertices before → after", format!("{} → {}", first.vertices, last.vertices)),
        Number::new("triangles before → after", format!("{} → {}", first.triangles, last.triangles)),
        Number::new("vertices after subdivision that repeat another's position (uv seam copies, moved together)", seam_vertices),
        Number::new("open edges (seams welded), before → after displacement", format!("{} → {}", closed_before.open, closed_after.open)),
        Number::new("max vertex displacement (model units)", format!("{} ({:.1} % of R)", format_number(max_vertex_move), 100.0 * max_vertex_move / r)),
        Number::new("max shading-point move, tutor / course (view units)", format!("{} / {}", format_number(max_move(&shader)), format_number(max_move(&course_shader)))),
        Number::new("silhouette pixels gained / lost", format!("{gained} / {lost}")),
        Number::new("coverage changed by the displacement shader", format!("{} px (tutor), {} px (course)", tutor_diff.coverage_changed, course_diff.coverage_changed)),
        Number::new("mean |bump − displacement|, tutor / course (0–255)", format!("{:.2} / {:.2}", tutor_diff.mean, course_diff.mean)),
    ];
    let blocks = vec![TextBlock {
        title: "Subdivision levels (7.4): V' = V + E, E' = 2E + 3T (each edge splits in two, each triangle adds three inner edges), T' = 4T".into(),
        body: level_table(&rows),
    }];
    Ok(LessonRun { figures, numbers, blocks, ..Default::default() })
}
