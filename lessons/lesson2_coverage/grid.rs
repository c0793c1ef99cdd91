//! Figure 1: the zoomed pixel grid. Each pixel is a large square with its centre dot; the
//! covered ones are filled, the bounding box is dashed, and a few pixels carry their α β γ.
//! Also the drawing helpers the other figures share (the view, the canvas, the triangle).

use crate::t;
use glam::Vec2;

use super::scene::{centre, oriented_edges, Scene};
use crate::figure::{panels, Panel, BACKGROUND};
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{PixelMap, PixelRect, ScreenTriangle};
use crate::text;

/// Fill of a covered pixel.
pub const COVERED: [u8; 3] = [51, 102, 153];
/// Fill of a pixel inside the bounding box but not covered.
pub const IN_BOX: [u8; 3] = [44, 44, 52];
/// Text colours of α, β, γ (the red, green, blue of figure 2, lightened for dark boxes).
pub const GREEK: [[u8; 4]; 3] = [[255, 130, 130, 255], [130, 235, 130, 255], [150, 180, 255, 255]];

/// A region of the screen (pixels, y up) and how many output pixels each pixel becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct View {
    /// The pixels shown.
    pub region: PixelRect,
    /// Output pixels per screen pixel.
    pub zoom: u32,
}

impl View {
    /// The whole image when it has at most `max` pixels a side; otherwise `rect` grown by one
    /// pixel, cut to a `max` window around `anchor` when still larger. The zoom fits the
    /// region into about `target` output pixels, between 2 and `max_zoom`.
    pub fn around(
        scene: &Scene,
        rect: PixelRect,
        anchor: Vec2,
        max: (u32, u32),
        target: (u32, u32),
        max_zoom: u32,
    ) -> View {
        let region = if scene.width <= max.0 && scene.height <= max.1 {
            scene.full_rect()
        } else {
            let grow = |lo: u32, hi: u32, size: u32, max: u32, at: f32| -> (u32, u32) {
                let (lo, hi) = (lo.saturating_sub(1), (hi + 1).min(size - 1));
                if hi - lo < max {
                    return (lo, hi);
                }
                // A window of `max` pixels centred on the anchor, kept inside [lo, hi].
                let at = at.clamp(lo as f32, hi as f32 + 1.0);
                let start = ((at - max as f32 / 2.0).floor().max(lo as f32) as u32).min(hi + 1 - max);
                (start, start + max - 1)
            };
            let (x0, x1) = grow(rect.x0, rect.x1, scene.width, max.0, anchor.x);
            let (y0, y1) = grow(rect.y0, rect.y1, scene.height, max.1, anchor.y);
            PixelRect { x0, y0, x1, y1 }
        };
        let (w, h) = (region.x1 - region.x0 + 1, region.y1 - region.y0 + 1);
        let zoom = (target.0 / w).min(target.1 / h).clamp(2, max_zoom);
        View { region, zoom }
    }

    /// Whether screen pixel (x, y) is in the region.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        (self.region.x0..=self.region.x1).contains(&x) && (self.region.y0..=self.region.y1).contains(&y)
    }

    /// The pixels of the region, bottom row first.
    pub fn pixels(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        (self.region.y0..=self.region.y1)
            .flat_map(move |y| (self.region.x0..=self.region.x1).map(move |x| (x, y)))
    }
}

/// A zoomed canvas of the view with each pixel filled by `fill` (background where `None`)
/// and, when the squares are big enough to see, the pixel grid.
pub fn canvas(scene: &Scene, view: &View, fill: impl Fn(u32, u32) -> Option<[u8; 3]>) -> Overlay {
    let h = scene.height;
    let img = image::RgbImage::from_fn(scene.width, h, |x, row| {
        let y = h - 1 - row;
        let c = if view.contains(x, y) { fill(x, y) } else { None };
        image::Rgb(c.unwrap_or(BACKGROUND))
    });
    let mut ov = Overlay::zoomed(&img, view.region, view.zoom);
    if view.zoom >= 6 {
        ov.pixel_grid(Style::GRID);
    }
    ov.text_size = (view.zoom as f32 * 0.3).clamp(12.0, 15.0);
    ov
}

/// The centre dots of the view: filled white where `covered`, a grey ring elsewhere.
pub fn centre_dots(ov: &mut Overlay, view: &View, covered: impl Fn(u32, u32) -> bool) {
    if view.zoom < 10 {
        return;
    }
    let r = (view.zoom as f32 * 0.07).clamp(1.5, 3.5);
    for (x, y) in view.pixels() {
        if covered(x, y) {
            ov.point(centre(x, y), r, Style::solid([255, 255, 255, 255], 1.0));
        } else {
            ov.ring(centre(x, y), r, Style::CENTRE);
        }
    }
}

/// Screen vertices of a triangle as 2-D points.
pub fn corners(tri: &ScreenTriangle) -> [Vec2; 3] {
    tri.v.map(|p| p.truncate())
}

/// The triangle's edges in `style`, its vertices named `names`, and with `edge_names` the
/// edge opposite each vertex named (E_bc, E_ca, E_ab). Labels sit on a pixel corner just
/// outside the triangle, the spot farthest from the centre dots, so they hide none; the
/// spots are returned.
pub fn triangle(
    ov: &mut Overlay,
    tri: &ScreenTriangle,
    style: Style,
    names: [&str; 3],
    edge_names: bool,
) -> Vec<Vec2> {
    let mut spots = Vec::new();
    let v = corners(tri);
    ov.polygon(&v, style, None);
    let centroid = (v[0] + v[1] + v[2]) / 3.0;
    let outside = |p: Vec2| oriented_edges(tri, p).min_element() < 0.0;
    // Labels whose spot is off the canvas would be pushed onto its border: leave them out.
    let (w, h) = ov.size();
    let shown = |ov: &Overlay, p: Vec2| {
        let (x, y) = ov.to_canvas(p);
        x >= 0.0 && y >= 0.0 && x <= w as f32 && y <= h as f32
    };
    for k in 0..3 {
        let out = (v[k] - centroid).normalize_or_zero();
        let spot = corner_near(v[k], v[k] + out * 0.6, ov.zoom(), &outside);
        if shown(ov, spot) {
            ov.label(spot, names[k], Anchor::Centre);
            spots.push(spot);
        }
    }
    if edge_names {
        for k in 0..3 {
            let (p, q) = (v[(k + 1) % 3], v[(k + 2) % 3]);
            let mid = (p + q) / 2.0;
            // Outside this edge, by at least a quarter pixel.
            let beyond = |s: Vec2| {
                let e = oriented_edges(tri, s)[k];
                e < 0.0 && e.abs() / (q - p).length() > 0.25
            };
            let out = (mid - v[k]).normalize_or_zero();
            let spot = corner_near(mid, mid + out * 0.7, ov.zoom(), &beyond);
            let name = format!("E_{}{}", names[(k + 1) % 3], names[(k + 2) % 3]);
            if shown(ov, spot) {
                ov.label(spot, &name, Anchor::Centre);
                spots.push(spot);
            }
        }
    }
    spots
}

/// The pixel corner (integer x, y) nearest `p` that passes `ok`, or `p` itself when no
/// corner nearby passes. Small pixels have no room between dots: then `p`, 14 output pixels
/// from where it was aimed, `from`.
fn corner_near(from: Vec2, p: Vec2, zoom: f32, ok: &impl Fn(Vec2) -> bool) -> Vec2 {
    if zoom < 16.0 {
        return from + (p - from).normalize_or_zero() * 14.0 / zoom;
    }
    let base = p.round();
    (-1..=1)
        .flat_map(|dy| (-1..=1).map(move |dx| base + Vec2::new(dx as f32, dy as f32)))
        .filter(|&c| ok(c))
        .min_by(|a, b| a.distance_squared(p).total_cmp(&b.distance_squared(p)))
        .unwrap_or(p)
}

/// Writes α β γ on the square of pixel (x, y): α above the centre dot, β below it on the
/// left, γ below it on the right, each in its figure-2 colour. The lower two may reach a
/// little into the neighbouring squares, never as far as their centre dots.
fn write_barycentrics(ov: &mut Overlay, x: u32, y: u32, bary: glam::Vec3) {
    let z = ov.zoom();
    let (cx, cy) = ov.to_canvas(Vec2::new(x as f32, y as f32 + 1.0));
    let size = ov.text_size;
    ov.text_size = (z * 0.2).clamp(10.0, 13.0);
    let texts: Vec<String> =
        ["α", "β", "γ"].iter().zip(bary.to_array()).map(|(g, v)| format!("{g}{}", short(v))).collect();
    let (th, pad) = (text::measure("Ag", ov.text_size).1, 3.0);
    let w: Vec<f32> = texts.iter().map(|t| text::measure(t, ov.text_size).0).collect();
    let mid = cx + z / 2.0;
    let spots = [
        (mid - w[0] / 2.0, cy + pad),
        (mid - 2.0 - pad - w[1], cy + z - th - pad),
        (mid + 2.0 + pad, cy + z - th - pad),
    ];
    for k in 0..3 {
        ov.text_box(spots[k].0, spots[k].1, &texts[k], GREEK[k]);
    }
    ov.text_size = size;
}

/// A barycentric coordinate in few characters: ".31", "1", "−.12", "0" when exactly 0 (the
/// centre is on the edge), "−.004" when it is only just negative.
pub fn short(v: f32) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if (v - 1.0).abs() < 0.005 {
        return "1".into();
    }
    let s = if v.abs() < 0.005 { format!("{v:.3}") } else { format!("{v:.2}") };
    s.replacen("0.", ".", 1).replace('-', "−")
}

/// Figure 1 and its numbers, for the scene's first triangle on the image.
pub fn figure(scene: &Scene, learner: bool) -> (Figure, Vec<Number>) {
    let (k, bbox) = scene.focus().expect("a scene has a triangle on the image");
    let tri = &scene.triangles[k];
    let v = corners(tri);
    let view = View::around(scene, bbox, v[0], (20, 15), (780, 590), 64);
    let mut covered = PixelMap::new(scene.width, scene.height);
    let mut n_covered = 0usize;
    // The library's bounding-box scan decides coverage (2.3) and hands over α, β, γ (2.2).
    tri.for_each_covered(scene.width, scene.height, |x, y, _bary| {
        covered.set(x, y, Some(()));
        n_covered += 1;
    });
    let is_covered = |x: u32, y: u32| covered.at(x, y).is_some();
    let in_box = |x: u32, y: u32| (bbox.x0..=bbox.x1).contains(&x) && (bbox.y0..=bbox.y1).contains(&y);
    let mut ov = canvas(scene, &view, |x, y| {
        if is_covered(x, y) {
            Some(COVERED)
        } else if in_box(x, y) {
            Some(IN_BOX)
        } else {
            None
        }
    });
    // (2.5) the clamped box that the scan visits.
    ov.pixel_rect(bbox, Style::BBOX);
    let spots = triangle(&mut ov, tri, Style::EDGE, ["a", "b", "c"], true);
    centre_dots(&mut ov, &view, is_covered);
    let labelled =
        if view.zoom >= 40 { pick_pixels(tri, &view, &bbox, &is_covered, &spots) } else { Vec::new() };
    for &(x, y) in &labelled {
        // (2.2) the library's barycentrics at the centre.
        write_barycentrics(&mut ov, x, y, tri.barycentric(centre(x, y)));
    }
    let area = tri.area2.abs() / 2.0;
    let share = n_covered as f64 / bbox.area() as f64;
    let (bw, bh) = (bbox.x1 - bbox.x0 + 1, bbox.y1 - bbox.y0 + 1);
    let crop = view.region != scene.full_rect();
    let caption_top =
        t!("lesson2-label-grid-panel", covered = n_covered, bw = bw, bh = bh, area = bbox.area());
    let picture = panels(&[Panel::new(ov.into_image(), caption_top)], 1);
    let which = if learner {
        t!("lesson2-figure-grid-which-learner", index = scene.input_index[k], scene = scene.name.as_str())
    } else {
        t!("lesson2-figure-grid-which-lesson")
    };
    let cropped = if crop {
        t!(
            "lesson2-figure-grid-cropped",
            x0 = view.region.x0,
            x1 = view.region.x1,
            y0 = view.region.y0,
            y1 = view.region.y1
        )
    } else {
        String::new()
    };
    let mut caption = crate::i18n::lead(t!(
        "lesson2-figure-grid-caption",
        which = which,
        width = scene.width,
        height = scene.height,
        z = view.zoom,
        cropped = cropped
    ));
    if labelled.is_empty() {
        caption.push_str(&t!("lesson2-figure-grid-caption-small"));
    } else {
        caption.push_str(&t!("lesson2-figure-grid-caption-labelled"));
    }
    let numbers = vec![
        Number::new(t!("lesson2-number-grid-covered"), n_covered),
        Number::new(
            t!("lesson2-number-grid-box"),
            t!("lesson2-number-grid-box-value", bw = bw, bh = bh, area = bbox.area()),
        ),
        Number::new(t!("lesson2-number-grid-share"), format!("{:.1} %", share * 100.0)),
        Number::new(
            t!("lesson2-number-grid-area"),
            t!("lesson2-number-grid-area-value", area = format!("{area:.2}")),
        ),
    ];
    let fig = Figure {
        file: "lesson2_grid.png".into(),
        title: t!("lesson2-figure-grid-title"),
        caption,
        tags: vec!["2.1", "2.2", "2.3", "2.5"],
        numbers: numbers.clone(),
        picture: Picture::Png(picture),
    };
    (fig, numbers)
}

/// A few pixels worth labelling: the covered ones nearest each vertex and the centroid, and
/// two uncovered ones in the box just outside an edge (where one coordinate is negative);
/// none next to another or touching a label spot.
fn pick_pixels(
    tri: &ScreenTriangle,
    view: &View,
    bbox: &PixelRect,
    covered: &impl Fn(u32, u32) -> bool,
    spots: &[Vec2],
) -> Vec<(u32, u32)> {
    let v = corners(tri);
    let centroid = (v[0] + v[1] + v[2]) / 3.0;
    let free = |x: u32, y: u32| {
        let (x, y) = (x as f32, y as f32);
        spots.iter().all(|s| !(s.x >= x - 0.5 && s.x <= x + 1.5 && s.y >= y - 0.2 && s.y <= y + 1.2))
    };
    // Not on the border of a cropped view, where the labels would be cut.
    let r = &view.region;
    let inner =
        |x: u32, y: u32| (x > r.x0 || x == 0) && (y > r.y0 || y == 0) && x < r.x1.max(1) && y < r.y1.max(1);
    let in_both = |x: u32, y: u32| {
        view.contains(x, y)
            && inner(x, y)
            && (bbox.x0..=bbox.x1).contains(&x)
            && (bbox.y0..=bbox.y1).contains(&y)
            && free(x, y)
    };
    let nearest = |target: Vec2, want: bool, taken: &[(u32, u32)]| {
        view.pixels()
            .filter(|&(x, y)| in_both(x, y) && covered(x, y) == want && !taken.contains(&(x, y)))
            .filter(|&(x, y)| taken.iter().all(|&(tx, ty)| tx.abs_diff(x) + ty.abs_diff(y) > 1))
            .min_by(|&(ax, ay), &(bx, by)| {
                let da = centre(ax, ay).distance_squared(target);
                let db = centre(bx, by).distance_squared(target);
                da.total_cmp(&db)
            })
    };
    let mut picked = Vec::new();
    for target in [v[0], v[1], v[2], centroid] {
        if let Some(p) = nearest(target, true, &picked) {
            picked.push(p);
        }
    }
    for k in [2, 0] {
        let (p, q) = (v[(k + 1) % 3], v[(k + 2) % 3]);
        let mid = (p + q) / 2.0;
        let out = (mid - v[k]).normalize_or_zero();
        if let Some(p) = nearest(mid + out * 1.5, false, &picked) {
            picked.push(p);
        }
    }
    picked
}
