//! Figures 1 and 2: the textured model, and one triangle seen in uv space (its footprint on the
//! texture) and on screen, with one pixel followed from screen to uv to texel.

use crate::t;
use glam::{Vec2, Vec3};

use super::scene::{self, Look, Lookup, Render};
use crate::figure::{panels, Panel};
use crate::framebuffer::to_rgb8;
use crate::lesson::{Figure, Number, Picture};
use crate::mesh::Mesh;
use crate::overlay::{Overlay, Style};
use crate::raster::PixelRect;
use crate::text;
use crate::texture::{Filter, Texture};

/// Lines over a halo of the opposite brightness: white on dark images, black on bright ones.
const LINE: Style = Style::solid([255, 255, 255, 255], 2.0);
const HALO: Style = Style::solid([0, 0, 0, 190], 5.0);
const LINE_ON_BRIGHT: Style = Style::solid([0, 0, 0, 255], 2.0);
const HALO_ON_BRIGHT: Style = Style::solid([255, 255, 255, 200], 5.0);
/// The highlighted texel and pixel.
const PICK: Style = Style::solid([255, 60, 200, 255], 2.5);

/// Figure 1: the model lit with a grey kd, the texture alone, and both together (5.4).
pub fn textured_model(mesh: &Mesh, texture: &Texture, size: (u32, u32)) -> Figure {
    let m = scene::model_matrices(mesh, size);
    let lookup = Lookup::Shared(Filter::Bilinear);
    let plain = scene::render(mesh, &m, size, texture, Look::PlainBlinnPhong, lookup);
    let unlit = scene::render(mesh, &m, size, texture, Look::TextureOnly, lookup);
    let lit = scene::render(mesh, &m, size, texture, Look::TexturedBlinnPhong, lookup);
    let picture = panels(
        &[
            Panel::rgb(&plain.framebuffer.to_image(), t!("lesson5-figures-textured-model-1")),
            Panel::rgb(&unlit.framebuffer.to_image(), t!("lesson5-figures-textured-model-2")),
            Panel::rgb(&lit.framebuffer.to_image(), t!("lesson5-figures-textured-model-3")),
        ],
        3,
    );
    let stats = lit.stats;
    Figure {
        file: "lesson5_textured_model.png".into(),
        title: t!("lesson5-figures-textured-model-4"),
        caption: t!(
            "lesson5-figures-textured-model-5",
            v1 = scene::ANGLE,
            v2 = scene::DISTANCE,
            v3 = scene::ELEVATION,
            v4 = size.0,
            v5 = size.1
        ),
        tags: vec!["5.4", "5.3"],
        numbers: vec![
            Number::new(
                t!("lesson5-figures-textured-model-6"),
                stats.shaded.min(lit.framebuffer.covered_count()),
            ),
            Number::new(
                t!("lesson5-figures-textured-model-7"),
                format!("{} / {}", stats.triangles - stats.skipped(), stats.skipped()),
            ),
            Number::new(t!("lesson5-figures-textured-model-8"), t!("lesson5-figures-textured-model-9")),
        ],
        picture: Picture::Png(picture),
    }
}

/// Figure 2: the triangle with the most visible pixels, its three uvs on the texture (whole and
/// zoomed) and its outline on the model (whole and zoomed), with the pixel nearest its
/// centroid followed to its texel. `None` when no triangle is visible.
pub fn footprint(mesh: &Mesh, texture: &Texture, size: (u32, u32)) -> Option<(Figure, Vec<Number>)> {
    let uvs = mesh.uvs.as_ref()?;
    let m = scene::model_matrices(mesh, size);
    // Nearest and unlit, so the pixel shows exactly the texel it looked up.
    let render = scene::render(mesh, &m, size, texture, Look::TextureOnly, Lookup::Shared(Filter::Nearest));
    let fb = &render.framebuffer;
    let mut counts = vec![0usize; mesh.triangles.len()];
    for &id in fb.id.iter().filter(|&&id| id >= 0) {
        counts[id as usize] += 1;
    }
    let (tri, &visible) = counts.iter().enumerate().max_by_key(|&(i, c)| (*c, std::cmp::Reverse(i)))?;
    if visible == 0 {
        return None;
    }
    let corners = mesh.triangle(tri);
    let tri_uv = corners.map(|i| uvs[i]);
    let tri_screen = [0, 1, 2].map(|k| scene::project(&m, size, mesh.positions[corners[k]]));
    let tri_screen = [tri_screen[0]?, tri_screen[1]?, tri_screen[2]?];
    let centroid = (tri_screen[0] + tri_screen[1] + tri_screen[2]) / 3.0;
    // The pixel of this triangle whose centre is nearest the centroid.
    let (px, py) = (0..fb.height)
        .flat_map(|y| (0..fb.width).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.id[fb.index(x, y)] == tri as i32)
        .min_by(|a, b| {
            let d = |&(x, y): &(u32, u32)| {
                (Vec2::new(x as f32 + 0.5, y as f32 + 0.5) - centroid).length_squared()
            };
            d(a).total_cmp(&d(b))
        })?;
    let p_uv = *render.uv.at(px, py)?;
    // (5.1) The texel the pixel read.
    let p_texel = texture.texel_index(p_uv);
    let texels = tri_uv.map(|uv| texture.texel_index(uv));
    let colour = to_rgb8(fb.get(px, py));
    let texel_colour = to_rgb8(texture.texel(p_texel.0, p_texel.1).truncate());

    let side = size.0.min(size.1).max(360);
    let (zoomed_texture, crop) = texture_zoom(texture, side, &tri_uv, &texels, p_uv, p_texel);
    let whole_texture = texture_panel(texture, side, &tri_uv, p_uv, crop);
    let zoom_rect = screen_region(&tri_screen, size);
    let whole_model = model_panel(&render, &tri_screen, zoom_rect);
    let zoomed_model = model_zoom(&render, &tri_screen, zoom_rect, side, (px, py));
    let picture = panels(
        &[
            Panel::new(whole_texture, t!("lesson5-figures-footprint-1")),
            Panel::new(zoomed_texture, t!("lesson5-figures-footprint-2", v1 = p_texel.0, v2 = p_texel.1)),
            Panel::new(whole_model, t!("lesson5-figures-footprint-3", tri = tri)),
            Panel::new(zoomed_model, t!("lesson5-figures-footprint-4", px = px, py = py)),
        ],
        2,
    );
    let uv_text = |uv: Vec2| format!("({:.4}, {:.4})", uv.x, uv.y);
    let mut numbers = vec![Number::new(
        t!("lesson5-figures-footprint-5"),
        t!("lesson5-figures-footprint-6", tri = tri, visible = visible),
    )];
    for k in 0..3 {
        numbers.push(Number::new(
            t!("lesson5-figures-footprint-7", k = k),
            t!("lesson5-figures-footprint-8", v1 = uv_text(tri_uv[k]), v2 = texels[k].0, v3 = texels[k].1),
        ));
    }
    numbers.push(Number::new(
        t!("lesson5-figures-footprint-9"),
        t!("lesson5-figures-footprint-10", px = px, py = py),
    ));
    numbers.push(Number::new(
        t!("lesson5-figures-footprint-11"),
        t!("lesson5-figures-footprint-12", v1 = uv_text(p_uv), v2 = p_texel.0, v3 = p_texel.1),
    ));
    numbers.push(Number::new(
        t!("lesson5-figures-footprint-13"),
        t!(
            "lesson5-figures-footprint-14",
            colour = format!("{:?}", colour),
            texel_colour = format!("{:?}", texel_colour)
        ),
    ));
    let figure = Figure {
        file: "lesson5_footprint.png".into(),
        title: t!("lesson5-figures-footprint-15"),
        caption: t!(
            "lesson5-figures-footprint-16",
            tri = tri,
            v2 = uv_text(p_uv),
            v3 = p_texel.0,
            v4 = p_texel.1,
            colour = format!("{:?}", texel_colour)
        ),
        tags: vec!["5.1", "5.2"],
        numbers: numbers.clone(),
        picture: Picture::Png(picture),
    };
    Some((figure, numbers))
}

/// The texture scaled to fit `side`×`side` in uv space, with the triangle's footprint and the
/// point P.
fn texture_panel(
    texture: &Texture,
    side: u32,
    tri_uv: &[Vec2; 3],
    p_uv: Vec2,
    crop: (i64, i64, i64, i64),
) -> image::RgbaImage {
    let k = side as f32 / texture.width.max(texture.height) as f32;
    let (w, h) = (
        ((texture.width as f32 * k).round() as u32).max(1),
        ((texture.height as f32 * k).round() as u32).max(1),
    );
    let filter =
        if k < 1.0 { image::imageops::FilterType::Triangle } else { image::imageops::FilterType::Nearest };
    let img = image::imageops::resize(&scene::texture_image(texture), w, h, filter);
    let mut o = Overlay::from_image(&img, 1);
    // The overlay's coordinates have y up, as v: uv (u, v) sits at (u·w, v·h).
    let at = |uv: Vec2| Vec2::new(uv.x * w as f32, uv.y * h as f32);
    let pts = tri_uv.map(at);
    // The zoomed texels: columns crop.0 … crop.1, rows crop.2 … crop.3 from the top.
    let (tw, th) = (texture.width as f32, texture.height as f32);
    let box_lo = at(Vec2::new(crop.0 as f32 / tw, 1.0 - (crop.3 + 1) as f32 / th));
    let box_hi = at(Vec2::new((crop.1 + 1) as f32 / tw, 1.0 - crop.2 as f32 / th));
    let zoom_box = [box_lo, Vec2::new(box_hi.x, box_lo.y), box_hi, Vec2::new(box_lo.x, box_hi.y)];
    o.polygon(&zoom_box, Style::BBOX, None);
    let on_bright = bright(texture.texels.iter().map(|t| t.truncate()));
    outline(&mut o, &pts, on_bright);
    o.point(at(p_uv), 3.0, PICK);
    let corners = [
        (Vec2::new(0.0, 0.0), t!("lesson5-figures-texture-panel-1")),
        (Vec2::new(1.0, 1.0), t!("lesson5-figures-texture-panel-2")),
    ];
    for (uv, label) in corners {
        let inward = Vec2::splat(0.5);
        place_label(&mut o, at(uv + (inward - uv) * 0.02), at(uv), &[&label]);
    }
    let c = (pts[0] + pts[1] + pts[2]) / 3.0;
    place_label(&mut o, box_hi, (box_lo + box_hi) / 2.0, &[&t!("lesson5-label-zoomed")]);
    let lowest = pts.iter().copied().fold(pts[0], |a, b| if b.y < a.y { b } else { a });
    place_label(&mut o, lowest, c, &[&t!("lesson5-figures-texture-panel-3")]);
    o.into_image()
}

/// The texels around the footprint, each a square of several pixels: the triangle, its
/// vertices labelled with uv and texel, and P's texel highlighted. Returns the image and the
/// crop (first and last column, first and last row).
fn texture_zoom(
    texture: &Texture,
    side: u32,
    tri_uv: &[Vec2; 3],
    texels: &[(i64, i64); 3],
    p_uv: Vec2,
    p_texel: (i64, i64),
) -> (image::RgbaImage, (i64, i64, i64, i64)) {
    let (tw, th) = (texture.width as f32, texture.height as f32);
    // Texel-space points: x = u·W from the left, y = (1 − v)·H from the top.
    let xy = tri_uv.map(|uv| Vec2::new(uv.x * tw, (1.0 - uv.y) * th));
    let lo = xy[0].min(xy[1]).min(xy[2]);
    let hi = xy[0].max(xy[1]).max(xy[2]);
    let extent = (hi - lo).max_element();
    let span = (extent * 1.9 + 4.0).ceil().min(tw.max(th)) as i64;
    let centre = (lo + hi) / 2.0;
    let start = |c: f32, n: u32| ((c - span as f32 / 2.0).floor() as i64).clamp(0, (n as i64 - span).max(0));
    let (i0, j0) = (start(centre.x, texture.width), start(centre.y, texture.height));
    let (i1, j1) =
        ((i0 + span - 1).min(texture.width as i64 - 1), (j0 + span - 1).min(texture.height as i64 - 1));
    let (cw, ch) = ((i1 - i0 + 1) as u32, (j1 - j0 + 1) as u32);
    let k = side as f32 / cw.max(ch) as f32;
    let k = if k >= 1.0 { k.floor() } else { k };
    let crop = image::RgbImage::from_fn(cw, ch, |x, y| {
        image::Rgb(to_rgb8(texture.texel(i0 + x as i64, j0 + y as i64).truncate()))
    });
    let (w, h) = (((cw as f32 * k).round() as u32).max(1), ((ch as f32 * k).round() as u32).max(1));
    let img = image::imageops::resize(&crop, w, h, image::imageops::FilterType::Nearest);
    let mut o = Overlay::from_image(&img, 1);
    o.text_size = 15.0;
    // Texel space (x right, y down from row j0) to the overlay's (y up).
    let at = |p: Vec2| Vec2::new((p.x - i0 as f32) * k, (j1 + 1) as f32 * k - p.y * k);
    if k >= 8.0 {
        for i in 0..=cw {
            o.segment(
                at(Vec2::new((i0 + i as i64) as f32, j0 as f32)),
                at(Vec2::new((i0 + i as i64) as f32, (j1 + 1) as f32)),
                Style::GRID,
            );
        }
        for j in 0..=ch {
            o.segment(
                at(Vec2::new(i0 as f32, (j0 + j as i64) as f32)),
                at(Vec2::new((i1 + 1) as f32, (j0 + j as i64) as f32)),
                Style::GRID,
            );
        }
    }
    let (pi, pj) = (p_texel.0 as f32, p_texel.1 as f32);
    let square =
        [Vec2::new(pi, pj), Vec2::new(pi + 1.0, pj), Vec2::new(pi + 1.0, pj + 1.0), Vec2::new(pi, pj + 1.0)];
    o.polygon(&square.map(at), PICK, Some([255, 60, 200, 70]));
    o.point(at(Vec2::new(p_uv.x * tw, (1.0 - p_uv.y) * th)), 3.0, PICK);
    let pts = xy.map(at);
    let on_bright = bright(crop.pixels().map(|p| Vec3::from_array(p.0.map(|c| c as f32 / 255.0))));
    outline(&mut o, &pts, on_bright);
    let c = (pts[0] + pts[1] + pts[2]) / 3.0;
    for k in 0..3 {
        o.point(pts[k], 4.0, if on_bright { LINE_ON_BRIGHT } else { LINE });
        let lines = [
            t!(
                "lesson5-figures-texture-zoom-1",
                k = k,
                v2 = format_uv(tri_uv[k].x),
                v3 = format_uv(tri_uv[k].y)
            ),
            t!("lesson5-figures-texture-zoom-2", v1 = texels[k].0, v2 = texels[k].1),
        ];
        place_label(&mut o, pts[k], c, &[&lines[0], &lines[1]]);
    }
    place_label_clear(&mut o, at(Vec2::new(pi + 0.5, pj + 0.5)), k * 0.5, "P", &pts);
    (o.into_image(), (i0, i1, j0, j1))
}

fn format_uv(x: f32) -> String {
    format!("{x:.3}")
}

/// A square region of the screen around the triangle, for the zoomed model panel.
fn screen_region(tri: &[Vec2; 3], size: (u32, u32)) -> PixelRect {
    let lo = tri[0].min(tri[1]).min(tri[2]);
    let hi = tri[0].max(tri[1]).max(tri[2]);
    let span = ((hi - lo).max_element() * 1.6 + 6.0).ceil().min(size.0.min(size.1) as f32) as i64;
    let c = (lo + hi) / 2.0;
    let start =
        |c: f32, n: u32| ((c - span as f32 / 2.0).floor() as i64).clamp(0, (n as i64 - span).max(0)) as u32;
    let (x0, y0) = (start(c.x, size.0), start(c.y, size.1));
    let last = |s: u32, n: u32| (s as i64 + span - 1).min(n as i64 - 1) as u32;
    PixelRect { x0, y0, x1: last(x0, size.0), y1: last(y0, size.1) }
}

/// The whole model with the triangle outlined and the zoomed region boxed.
fn model_panel(render: &Render, tri: &[Vec2; 3], region: PixelRect) -> image::RgbaImage {
    let mut o = Overlay::from_framebuffer(&render.framebuffer, 1);
    o.pixel_rect(region, Style::BBOX);
    outline(&mut o, tri, covered_is_bright(render, region));
    let corner = Vec2::new(region.x1 as f32 + 1.0, region.y1 as f32 + 1.0);
    o.label(corner, &t!("lesson5-label-zoomed"), crate::overlay::Anchor::AboveRight);
    o.into_image()
}

/// The region around the triangle, each pixel a square, with the pixel grid, the triangle and P.
fn model_zoom(
    render: &Render,
    tri: &[Vec2; 3],
    region: PixelRect,
    side: u32,
    p: (u32, u32),
) -> image::RgbaImage {
    let n = (region.x1 - region.x0 + 1).max(region.y1 - region.y0 + 1);
    let zoom = (side / n).clamp(1, 40);
    let mut o = Overlay::zoomed(&render.framebuffer.to_image(), region, zoom);
    o.text_size = 15.0;
    if zoom >= 6 {
        o.pixel_grid(Style::GRID);
    }
    let on_bright = covered_is_bright(render, region);
    outline(&mut o, tri, on_bright);
    let c = (tri[0] + tri[1] + tri[2]) / 3.0;
    for (k, &v) in tri.iter().enumerate() {
        o.point(v, 4.0, if on_bright { LINE_ON_BRIGHT } else { LINE });
        place_label(&mut o, v, c, &[&format!("v{k}")]);
    }
    let centre = Vec2::new(p.0 as f32 + 0.5, p.1 as f32 + 0.5);
    let (x, y) = (p.0 as f32, p.1 as f32);
    let square = [Vec2::new(x, y), Vec2::new(x + 1.0, y), Vec2::new(x + 1.0, y + 1.0), Vec2::new(x, y + 1.0)];
    o.polygon(&square, PICK, None);
    o.point(centre, 3.0, PICK);
    place_label_clear(&mut o, centre, zoom as f32 * 0.5, "P", tri);
    o.into_image()
}

/// A closed outline over a halo: white on dark pictures, black on bright ones.
fn outline(o: &mut Overlay, pts: &[Vec2], on_bright: bool) {
    let (halo, line) = if on_bright { (HALO_ON_BRIGHT, LINE_ON_BRIGHT) } else { (HALO, LINE) };
    o.polygon(pts, halo, None);
    o.polygon(pts, line, None);
}

/// Whether colours are bright on average (mean luminance over 0.6).
fn bright(colours: impl Iterator<Item = Vec3>) -> bool {
    let (sum, n) = colours.fold((0.0, 0usize), |(s, n), c| (s + c.dot(Vec3::new(0.3, 0.59, 0.11)), n + 1));
    n > 0 && sum / n as f32 > 0.6
}

/// Whether the covered pixels of `region` are bright on average.
fn covered_is_bright(render: &Render, region: PixelRect) -> bool {
    let fb = &render.framebuffer;
    let pixels = (region.y0..=region.y1).flat_map(|y| (region.x0..=region.x1).map(move |x| (x, y)));
    bright(pixels.filter(|&(x, y)| fb.covered(x, y)).map(|(x, y)| fb.get(x, y)))
}

/// A one-line label beside point `p` (screen coordinates), `gap` output pixels from it, on the
/// side where its box stays farthest from the edges of the triangle `tri`.
fn place_label_clear(o: &mut Overlay, p: Vec2, gap: f32, label: &str, tri: &[Vec2; 3]) {
    let (w, h) = text::measure(label, o.text_size);
    let (px, py) = o.to_canvas(p);
    let corners = tri.map(|v| {
        let (x, y) = o.to_canvas(v);
        Vec2::new(x, y)
    });
    let distance_to_edges = |q: Vec2| {
        (0..3)
            .map(|k| {
                let (a, b) = (corners[k], corners[(k + 1) % 3]);
                let t = ((q - a).dot(b - a) / (b - a).length_squared().max(1e-6)).clamp(0.0, 1.0);
                (a + (b - a) * t - q).length()
            })
            .fold(f32::INFINITY, f32::min)
    };
    let reach = gap + 6.0 + 0.5 * w.max(h);
    let best = (0..8)
        .map(|k| {
            let angle = k as f32 * std::f32::consts::FRAC_PI_4;
            let centre = Vec2::new(px, py) + Vec2::new(angle.cos(), angle.sin()) * reach;
            // The box's clearance: its centre's distance to the edges minus its half-diagonal.
            (centre, distance_to_edges(centre) - 0.5 * Vec2::new(w, h).length())
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(Vec2::new(px, py), |(c, _)| c);
    o.text_box(best.x - w / 2.0, best.y - h / 2.0, label, [255, 255, 255, 255]);
}

/// Lines of text in one box placed beyond `p`, on the side away from `from`, so the box does
/// not cover the point or the shape around `from`.
pub fn place_label(o: &mut Overlay, p: Vec2, from: Vec2, lines: &[&str]) {
    let (px, py) = o.to_canvas(p);
    let (fx, fy) = o.to_canvas(from);
    let d = Vec2::new(px - fx, py - fy);
    let d = if d.length() > 1e-3 { d.normalize() } else { Vec2::new(0.7, -0.7) };
    let size = o.text_size;
    let line_h = text::measure("Ag", size).1 + 2.0;
    let w = lines.iter().map(|l| text::measure(l, size).0).fold(0.0, f32::max);
    let h = line_h * lines.len() as f32;
    // Far enough along d that the box's nearest side clears the point by 8 px.
    let reach = 8.0 + 0.5 * (w * d.x.abs() + h * d.y.abs()) / d.x.abs().max(d.y.abs()).max(0.5);
    let centre = Vec2::new(px, py) + d * reach;
    let (cw, ch) = o.size();
    let x = (centre.x - w / 2.0).clamp(4.0, (cw as f32 - w - 4.0).max(4.0));
    let y = (centre.y - h / 2.0).clamp(4.0, (ch as f32 - h - 4.0).max(4.0));
    for (k, line) in lines.iter().enumerate() {
        o.text_box(x, y + k as f32 * line_h, line, [255, 255, 255, 255]);
    }
}
