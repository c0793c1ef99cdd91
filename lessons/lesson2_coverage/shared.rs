//! Figures 3 and 4: two triangles that share an edge. Figure 3 colours each pixel by the
//! triangle that covers it and rings the centres lying exactly on the shared edge; figure 4
//! counts fragments per pixel under the top-left rule and under two naive inside tests.

use crate::t;
use glam::Vec2;

use super::grid::{canvas, centre_dots, corners, View};
use super::scene::{
    all_centres_on_shared_edges, centre, count, edge_hits, shared_edges, Counts, EdgeHits, InsideRule, Scene,
};
use crate::figure::{panels, Panel, BACKGROUND};
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::PixelRect;

/// Fill colours of the triangles in figure 3, by index.
const OWNER: [[u8; 3]; 6] =
    [[51, 110, 190], [215, 125, 45], [70, 160, 80], [170, 80, 170], [190, 175, 60], [60, 170, 170]];
/// Count colours: 1, 2, 3 or more fragments.
const COUNT: [[u8; 3]; 3] = [[60, 150, 110], [225, 50, 50], [235, 90, 235]];
/// Rings around centres on a shared edge.
const RING: Style = Style::solid([255, 255, 255, 255], 2.0);
/// Rings around holes.
const HOLE: Style = Style::solid([255, 60, 60, 255], 3.0);

fn count_colour(c: u32) -> Option<[u8; 3]> {
    match c {
        0 => None,
        1 => Some(COUNT[0]),
        2 => Some(COUNT[1]),
        _ => Some(COUNT[2]),
    }
}

/// Outlines of the triangles that reach into the view (at most a few hundred).
fn outlines(ov: &mut Overlay, scene: &Scene, region: PixelRect) {
    let mut drawn = 0;
    for tri in &scene.triangles {
        let Some(r) = tri.bounding_box(scene.width, scene.height) else {
            continue;
        };
        if r.x1 < region.x0 || r.x0 > region.x1 || r.y1 < region.y0 || r.y0 > region.y1 {
            continue;
        }
        ov.polygon(&corners(tri), Style::WIRE, None);
        drawn += 1;
        if drawn >= 400 {
            break;
        }
    }
}

/// A panel of fragment counts under `rule`, with shared-edge centres ringed and holes marked.
fn count_panel(scene: &Scene, view: &View, counts: &Counts, on_edges: &[(u32, u32)]) -> image::RgbaImage {
    let mut ov = canvas(scene, view, |x, y| count_colour(counts.at(x, y)));
    outlines(&mut ov, scene, view.region);
    centre_dots(&mut ov, view, |x, y| counts.at(x, y) > 0);
    let r = view.zoom as f32 * 0.3;
    for &(x, y) in on_edges.iter().filter(|&&(x, y)| view.contains(x, y)) {
        if counts.at(x, y) == 0 {
            ov.ring(centre(x, y), r.max(3.0), HOLE);
        } else if view.zoom >= 10 {
            ov.ring(centre(x, y), r, RING);
        }
    }
    ov.into_image()
}

/// The legend panel of figure 4, the size of the others.
fn legend_panel(size: (u32, u32)) -> image::RgbaImage {
    let mut ov = Overlay::blank(size.0, size.1, BACKGROUND, 1.0);
    ov.text_size = 15.0;
    let rows: [(Option<[u8; 3]>, String); 5] = [
        (None, t!("lesson2-shared-legend-panel-1")),
        (Some(COUNT[0]), t!("lesson2-shared-legend-panel-2")),
        (Some(COUNT[1]), t!("lesson2-shared-legend-panel-3")),
        (Some(COUNT[2]), t!("lesson2-shared-legend-panel-4")),
        (None, String::new()),
    ];
    let h = size.1 as f32;
    for (k, (fill, text)) in rows.iter().enumerate().take(4) {
        let y = 20.0 + k as f32 * 34.0;
        let sq = [
            Vec2::new(20.0, h - y),
            Vec2::new(44.0, h - y),
            Vec2::new(44.0, h - y - 24.0),
            Vec2::new(20.0, h - y - 24.0),
        ];
        let rgb = fill.unwrap_or(BACKGROUND);
        ov.polygon(&sq, Style::GRID, Some([rgb[0], rgb[1], rgb[2], 255]));
        ov.text_box(56.0, y + 3.0, text, [240, 240, 240, 255]);
    }
    let y = 20.0 + 4.0 * 34.0 + 12.0;
    ov.ring(Vec2::new(32.0, h - y), 9.0, RING);
    ov.text_box(56.0, y - 9.0, &t!("lesson2-shared-legend-panel-5"), [240, 240, 240, 255]);
    ov.ring(Vec2::new(32.0, h - y - 34.0), 9.0, HOLE);
    ov.text_box(56.0, y + 25.0, &t!("lesson2-shared-legend-panel-6"), [240, 240, 240, 255]);
    ov.into_image()
}

/// Figures 3 and 4 and their numbers.
pub fn figures(scene: &Scene, learner: bool) -> (Vec<Figure>, Vec<Number>) {
    let edges = shared_edges(scene);
    let on_edges = all_centres_on_shared_edges(scene, &edges);
    let rules = [InsideRule::TopLeft, InsideRule::Inclusive, InsideRule::Strict];
    let counts = rules.map(|rule| count(scene, rule));
    let hits: [EdgeHits; 3] = [0, 1, 2].map(|k| edge_hits(&counts[k], &on_edges));
    let right = &counts[0];

    // The view: around the first shared edge that has centres on it (else the first shared
    // edge, else the first triangle).
    let with_centres =
        edges.iter().find(|e| !super::scene::centres_on(scene, e).is_empty()).or(edges.first());
    let (rect, anchor) = match with_centres {
        Some(e) => {
            let clamp = |v: f32, size: u32| v.floor().clamp(0.0, size as f32 - 1.0) as u32;
            let (lo, hi) = (e.a.min(e.b), e.a.max(e.b));
            let rect = PixelRect {
                x0: clamp(lo.x, scene.width),
                y0: clamp(lo.y, scene.height),
                x1: clamp(hi.x, scene.width),
                y1: clamp(hi.y, scene.height),
            };
            (rect, (e.a + e.b) / 2.0)
        }
        None => {
            let (k, r) = scene.focus().expect("a scene has a triangle on the image");
            (r, corners(&scene.triangles[k])[0])
        }
    };
    let view = View::around(scene, rect, anchor, (20, 15), (900, 680), 48);

    // Figure 3: owners.
    let mut ov = canvas(scene, &view, |x, y| right.owner_at(x, y).map(|k| OWNER[k % OWNER.len()]));
    outlines(&mut ov, scene, view.region);
    for e in &edges {
        ov.segment(e.a, e.b, Style::solid([255, 255, 255, 255], 2.5));
    }
    centre_dots(&mut ov, &view, |x, y| right.at(x, y) > 0);
    let r = (view.zoom as f32 * 0.3).max(3.0);
    for &(x, y) in on_edges.iter().filter(|&&(x, y)| view.contains(x, y)) {
        ov.ring(centre(x, y), r, if right.at(x, y) == 0 { HOLE } else { RING });
    }
    for (k, tri) in scene.triangles.iter().enumerate().take(12) {
        let [a, b, c] = corners(tri);
        let g = (a + b + c) / 3.0;
        if view.contains(g.x.max(0.0) as u32, g.y.max(0.0) as u32) {
            ov.label(g, &format!("T{k}"), Anchor::Centre);
        }
    }
    let owners: Vec<String> = owner_tally(right, &on_edges);
    let top = if edges.is_empty() {
        t!("lesson2-shared-figures-1")
    } else {
        let key =
            if edges.len() == 1 { "lesson2-shared-figures-2" } else { "lesson2-shared-figures-2-edges" };
        t!(key, v1 = hits[0].centres, v3 = hits[0].once, v4 = hits[0].doubled, v5 = hits[0].holes)
    };
    let owner_img = panels(&[Panel::new(ov.into_image(), top)], 1);
    let which = if learner {
        t!("lesson2-shared-figures-3", name = scene.name.as_str())
    } else {
        t!("lesson2-shared-figures-4")
    };
    let owners =
        if owners.is_empty() { t!("lesson2-figure-shared-edge-no-owners") } else { owners.join(", ") };
    let mut caption = crate::i18n::lead(t!("lesson2-shared-figures-5", which = which, v2 = owners));
    if edges.is_empty() {
        caption.push_str(&t!("lesson2-shared-figures-6"));
    } else if !learner {
        caption.push_str(&t!("lesson2-shared-figures-7"));
    }
    let fig3 = Figure {
        file: "lesson2_shared_edge.png".into(),
        title: t!("lesson2-shared-figures-8"),
        caption,
        tags: vec!["2.1", "2.3"],
        numbers: vec![
            Number::new(t!("lesson2-shared-figures-9"), edges.len()),
            Number::new(t!("lesson2-shared-figures-10"), hits[0].centres),
            Number::new(t!("lesson2-shared-figures-11"), hits[0].once),
        ],
        picture: Picture::Png(owner_img),
    };

    // Figure 4: counts under the three rules.
    let small = View::around(scene, rect, anchor, (20, 15), (440, 330), 28);
    let mut list: Vec<Panel> = (0..3)
        .map(|k| {
            let c = &counts[k];
            let caption = t!(
                "lesson2-shared-figures-12",
                v1 = rules[k].label(),
                v2 = hits[k].doubled,
                v3 = hits[k].holes
            );
            Panel::new(count_panel(scene, &small, c, &on_edges), caption)
        })
        .collect();
    let size = list[0].image.dimensions();
    list.push(Panel::new(legend_panel(size), t!("lesson2-label-legend")));
    if small.region != scene.full_rect() {
        let whole = View::around(scene, scene.full_rect(), Vec2::ZERO, (u32::MAX, u32::MAX), (440, 330), 28);
        list.push(Panel::new(count_panel(scene, &whole, right, &on_edges), t!("lesson2-shared-figures-13")));
    }
    let picture = panels(&list, 2);
    let caption = t!(
        "lesson2-shared-figures-14",
        v1 = right.doubled(),
        v2 = if learner && right.doubled() > 0 { t!("lesson2-figure-counts-overlap") } else { String::new() },
        v3 = hits[1].doubled,
        v4 = hits[2].holes
    );
    let numbers = vec![
        Number::new(t!("lesson2-shared-figures-15"), edges.len()),
        Number::new(t!("lesson2-shared-figures-16"), hits[0].centres),
        Number::new(t!("lesson2-shared-figures-17"), hits[0].once),
        Number::new(t!("lesson2-shared-figures-18"), hits[1].doubled),
        Number::new(t!("lesson2-shared-figures-19"), hits[2].holes),
        Number::new(t!("lesson2-shared-figures-20"), right.doubled()),
    ];
    let numbers = [numbers, fragment_counts(&counts, &hits)].concat();
    let fig4 = Figure {
        file: "lesson2_counts.png".into(),
        title: t!("lesson2-shared-figures-21"),
        caption,
        tags: vec!["2.3"],
        numbers: numbers.clone(),
        picture: Picture::Png(picture),
    };
    (vec![fig3, fig4], numbers)
}

/// "12 in T0", per owning triangle, for the centres on shared edges.
fn owner_tally(counts: &Counts, on_edges: &[(u32, u32)]) -> Vec<String> {
    let mut tally: Vec<(usize, usize)> = Vec::new();
    for &(x, y) in on_edges {
        if let Some(k) = counts.owner_at(x, y) {
            match tally.iter_mut().find(|(t, _)| *t == k) {
                Some((_, n)) => *n += 1,
                None => tally.push((k, 1)),
            }
        }
    }
    tally.sort();
    tally.iter().take(8).map(|(k, n)| t!("lesson2-shared-owner-tally-1", n = n, k = k)).collect()
}

/// The three rules' fragment totals, each written as the top-left rule's total and what the
/// naive rule adds or loses on shared edges and on the other (outer) edges, so the sums check.
fn fragment_counts(counts: &[Counts; 3], hits: &[EdgeHits; 3]) -> Vec<Number> {
    let (right, inclusive, strict) = (counts[0].fragments(), counts[1].fragments(), counts[2].fragments());
    // Centres exactly on an edge that is not top or left: E ≥ 0 takes them, the rule does not.
    let outer_extra = inclusive as i64 - right as i64 - hits[1].doubled as i64;
    // Centres exactly on a top or left edge: the rule takes them, E > 0 does not.
    let outer_lost = right as i64 - strict as i64 - hits[2].holes as i64;
    vec![
        Number::new(
            t!("lesson2-shared-fragment-counts-1"),
            t!(
                "lesson2-shared-fragment-counts-2",
                right = right,
                v2 = counts[0].covered(),
                v3 = right - counts[0].covered()
            ),
        ),
        Number::new(
            t!("lesson2-shared-fragment-counts-3"),
            t!(
                "lesson2-shared-fragment-counts-4",
                inclusive = inclusive,
                right = right,
                v3 = hits[1].doubled,
                outer_extra = outer_extra
            ),
        ),
        Number::new(
            t!("lesson2-shared-fragment-counts-5"),
            t!(
                "lesson2-shared-fragment-counts-6",
                strict = strict,
                right = right,
                v3 = hits[2].holes,
                outer_lost = outer_lost
            ),
        ),
    ]
}
