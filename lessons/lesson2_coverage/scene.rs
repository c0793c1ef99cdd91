//! What a run of lesson 2 draws: the lesson's own triangles or the learner's scene file, as
//! screen-space triangles; coverage counts under the top-left rule and two wrong rules; and
//! the edges that two triangles share, with the pixel centres that lie exactly on them.

use crate::t;
use std::collections::HashMap;
use std::path::Path;

use glam::{Vec2, Vec3};

use crate::raster::{prepare, ClipVertex, Cull, PixelRect, ScreenTriangle, Skip};
use crate::scene_file::SceneFile;

/// Triangles on a `width`×`height` screen (pixels, y up), ready to scan.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Where the triangles came from, for captions.
    pub name: String,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The drawable triangles (pieces, after near-plane clipping), in order.
    pub triangles: Vec<ScreenTriangle>,
    /// For each piece, the index of the input triangle it came from.
    pub input_index: Vec<usize>,
    /// Number of input triangles.
    pub submitted: usize,
    /// Input triangles that produced nothing, and why.
    pub skipped: Vec<(usize, Skip)>,
}

impl Scene {
    /// Triangles given directly in screen pixels (the lesson's own, chosen so that centres fall
    /// exactly on edges).
    pub fn from_screen(name: &str, width: u32, height: u32, tris: &[[Vec2; 3]]) -> Scene {
        let mut scene = Scene::empty(name, width, height, tris.len());
        for (k, t) in tris.iter().enumerate() {
            match ScreenTriangle::new(t.map(|p| p.extend(0.0))) {
                Some(tri) => {
                    scene.triangles.push(tri);
                    scene.input_index.push(k);
                }
                None => scene.skipped.push((k, Skip::Degenerate)),
            }
        }
        scene
    }

    /// Clip-space triangles through the library's `prepare` (near clip, divide, viewport).
    pub fn from_clip(name: &str, width: u32, height: u32, tris: &[[ClipVertex; 3]]) -> Scene {
        let mut scene = Scene::empty(name, width, height, tris.len());
        for (k, t) in tris.iter().enumerate() {
            match prepare(t, width, height, Cull::None) {
                Ok((pieces, _clipped)) => {
                    for piece in pieces {
                        scene.triangles.push(piece.screen);
                        scene.input_index.push(k);
                    }
                }
                Err(skip) => scene.skipped.push((k, skip)),
            }
        }
        scene
    }

    /// The learner's scene file (`--scene`), at its own size or at `size` when given.
    pub fn load(path: &Path, size: Option<(u32, u32)>) -> anyhow::Result<(Scene, SceneFile)> {
        // The loader's message already names the file and the cause; keep it one line.
        let file = SceneFile::load(path).map_err(|e| anyhow::anyhow!("{e}"))?;
        let (width, height) = size.unwrap_or((file.width, file.height));
        let scene = Scene::from_clip(&path.display().to_string(), width, height, &file.triangles);
        if file.triangles.is_empty() {
            anyhow::bail!(t!("lesson2-scene-load-1", path = path.display()));
        }
        if scene.triangles.is_empty() {
            anyhow::bail!(t!(
                "lesson2-scene-load-2",
                path = path.display(),
                submitted = scene.submitted,
                skipped = scene.skip_summary()
            ));
        }
        if scene.focus().is_none() {
            anyhow::bail!(t!("lesson2-scene-load-3", path = path.display(), width = width, height = height));
        }
        Ok((scene, file))
    }

    fn empty(name: &str, width: u32, height: u32, submitted: usize) -> Scene {
        Scene {
            name: name.to_string(),
            width,
            height,
            triangles: Vec::new(),
            input_index: Vec::new(),
            submitted,
            skipped: Vec::new(),
        }
    }

    /// "2 non-finite, 1 degenerate", or "none".
    pub fn skip_summary(&self) -> String {
        let kinds = [
            (Skip::NonFinite, t!("lesson2-scene-skip-summary-1")),
            (Skip::Degenerate, t!("lesson2-scene-skip-summary-2")),
            (Skip::BehindNear, t!("lesson2-scene-skip-summary-3")),
            (Skip::BeyondFar, t!("lesson2-scene-skip-summary-4")),
            (Skip::Outside, t!("lesson2-scene-skip-summary-5")),
            (Skip::Culled, t!("lesson2-scene-skip-summary-culled")),
        ];
        let parts: Vec<String> = kinds
            .iter()
            .filter_map(|(kind, what)| {
                let n = self.skipped.iter().filter(|(_, s)| s == kind).count();
                (n > 0).then(|| t!("lesson2-scene-skip-summary-6", n = n, what = what))
            })
            .collect();
        if parts.is_empty() {
            t!("lesson2-scene-skip-summary-none")
        } else {
            parts.join(", ")
        }
    }

    /// The first triangle that lands on the image, with its clamped bounding box.
    pub fn focus(&self) -> Option<(usize, PixelRect)> {
        self.triangles
            .iter()
            .enumerate()
            .find_map(|(k, t)| t.bounding_box(self.width, self.height).map(|r| (k, r)))
    }

    /// The whole image as a pixel rectangle.
    pub fn full_rect(&self) -> PixelRect {
        PixelRect { x0: 0, y0: 0, x1: self.width - 1, y1: self.height - 1 }
    }
}

/// The centre of pixel (x, y): (x + ½, y + ½).
#[inline]
pub fn centre(x: u32, y: u32) -> Vec2 {
    Vec2::new(x as f32 + 0.5, y as f32 + 0.5)
}

/// The three edge functions (E_bc, E_ca, E_ab) at `p`, with the signs of a clockwise triangle
/// flipped so that inside is positive for both windings.
#[inline]
pub fn oriented_edges(tri: &ScreenTriangle, p: Vec2) -> Vec3 {
    // (2.1) the library's edge functions, one per edge.
    tri.edge_values(p) * tri.area2.signum()
}

/// Which inside test decides coverage. Only `TopLeft` is right; the two naive rules are here
/// to show what goes wrong on shared edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InsideRule {
    /// The library's test: inside every edge, or exactly on a top or left edge (2.3).
    TopLeft,
    /// Naive `E ≥ 0` on all three edges: a centre on a shared edge is hit by both triangles.
    Inclusive,
    /// Naive `E > 0` on all three edges: a centre on a shared edge is hit by neither.
    Strict,
}

impl InsideRule {
    /// Whether the centre `p` counts as covered by `tri` under this rule.
    pub fn covers(self, tri: &ScreenTriangle, p: Vec2) -> bool {
        match self {
            // (2.3) the top-left rule, as the rasterizer applies it.
            InsideRule::TopLeft => tri.covers(p),
            InsideRule::Inclusive => oriented_edges(tri, p).min_element() >= 0.0,
            InsideRule::Strict => oriented_edges(tri, p).min_element() > 0.0,
        }
    }

    /// A short name for captions.
    pub fn label(self) -> String {
        match self {
            InsideRule::TopLeft => t!("lesson2-scene-label-1"),
            InsideRule::Inclusive => t!("lesson2-scene-label-2"),
            InsideRule::Strict => t!("lesson2-scene-label-3"),
        }
    }
}

/// Fragments per pixel over all triangles (no depth test), and the first triangle to cover each.
#[derive(Clone, Debug)]
pub struct Counts {
    /// Width of the image.
    pub width: u32,
    /// Fragments per pixel, screen order (row 0 at the bottom).
    pub count: Vec<u32>,
    /// Index of the first triangle that covered the pixel, −1 for none.
    pub owner: Vec<i32>,
}

impl Counts {
    /// Fragments at pixel (x, y).
    pub fn at(&self, x: u32, y: u32) -> u32 {
        self.count[(y * self.width + x) as usize]
    }

    /// The first triangle covering (x, y), if any.
    pub fn owner_at(&self, x: u32, y: u32) -> Option<usize> {
        let o = self.owner[(y * self.width + x) as usize];
        (o >= 0).then_some(o as usize)
    }

    /// Pixels covered at least once.
    pub fn covered(&self) -> usize {
        self.count.iter().filter(|&&c| c > 0).count()
    }

    /// Pixels covered more than once.
    pub fn doubled(&self) -> usize {
        self.count.iter().filter(|&&c| c > 1).count()
    }

    /// All fragments.
    pub fn fragments(&self) -> usize {
        self.count.iter().map(|&c| c as usize).sum()
    }
}

/// Counts fragments per pixel under `rule`. The top-left rule goes through the library's own
/// bounding-box scan; the naive rules scan the same box with their own test.
pub fn count(scene: &Scene, rule: InsideRule) -> Counts {
    let (w, h) = (scene.width, scene.height);
    let n = w as usize * h as usize;
    let mut counts = Counts { width: w, count: vec![0; n], owner: vec![-1; n] };
    let mut add = |k: usize, x: u32, y: u32| {
        let i = (y * w + x) as usize;
        counts.count[i] += 1;
        if counts.owner[i] < 0 {
            counts.owner[i] = k as i32;
        }
    };
    for (k, tri) in scene.triangles.iter().enumerate() {
        if rule == InsideRule::TopLeft {
            tri.for_each_covered(w, h, |x, y, _bary| add(k, x, y));
            continue;
        }
        // (2.5) the same clamped box the library scans.
        let Some(r) = tri.bounding_box(w, h) else { continue };
        for y in r.y0..=r.y1 {
            for x in r.x0..=r.x1 {
                if rule.covers(tri, centre(x, y)) {
                    add(k, x, y);
                }
            }
        }
    }
    counts
}

/// An edge that two (or more) triangles share: same two screen vertices, bit for bit.
#[derive(Clone, Debug)]
pub struct SharedEdge {
    /// One end (the lexicographically smaller).
    pub a: Vec2,
    /// The other end.
    pub b: Vec2,
    /// The triangles that have it, with the index of the vertex opposite it in each.
    pub triangles: Vec<(usize, usize)>,
}

/// Every edge shared by at least two triangles of the scene.
pub fn shared_edges(scene: &Scene) -> Vec<SharedEdge> {
    let bits = |p: Vec2| [(p.x + 0.0).to_bits(), (p.y + 0.0).to_bits()];
    let mut map: HashMap<[u32; 4], (Vec2, Vec2, Vec<(usize, usize)>)> = HashMap::new();
    let mut order = Vec::new();
    for (k, tri) in scene.triangles.iter().enumerate() {
        for opposite in 0..3 {
            let p = tri.v[(opposite + 1) % 3].truncate();
            let q = tri.v[(opposite + 2) % 3].truncate();
            let (a, b) = if (p.x, p.y) <= (q.x, q.y) { (p, q) } else { (q, p) };
            let [ax, ay] = bits(a);
            let [bx, by] = bits(b);
            let key = [ax, ay, bx, by];
            let entry = map.entry(key).or_insert_with(|| {
                order.push(key);
                (a, b, Vec::new())
            });
            entry.2.push((k, opposite));
        }
    }
    order
        .iter()
        .filter_map(|key| {
            let (a, b, tris) = map.remove(key)?;
            (tris.len() >= 2).then_some(SharedEdge { a, b, triangles: tris })
        })
        .collect()
}

/// The pixel centres on the image that lie exactly on `edge` (its edge function is 0.0),
/// strictly between its ends. Walks the edge along its longer axis (one centre at most per
/// step, since the line crosses each column or row once), so it costs the edge's length.
pub fn centres_on(scene: &Scene, edge: &SharedEdge) -> Vec<(u32, u32)> {
    let (tri, opposite) = edge.triangles[0];
    let tri = &scene.triangles[tri];
    let d = edge.b - edge.a;
    let len2 = d.length_squared();
    let mut out = Vec::new();
    let mut test = |x: i64, y: i64| {
        if x < 0 || y < 0 || x >= scene.width as i64 || y >= scene.height as i64 {
            return;
        }
        let p = centre(x as u32, y as u32);
        let t = (p - edge.a).dot(d);
        // (2.1) exactly on the line of the edge, between its ends.
        if tri.edge_values(p)[opposite] == 0.0 && t > 0.0 && t < len2 {
            out.push((x as u32, y as u32));
        }
    };
    let walk_x = d.x.abs() >= d.y.abs();
    let (lo, hi) = if walk_x {
        (edge.a.x.min(edge.b.x), edge.a.x.max(edge.b.x))
    } else {
        (edge.a.y.min(edge.b.y), edge.a.y.max(edge.b.y))
    };
    let (lo, hi) = ((lo - 0.5).ceil().max(-1.0) as i64, (hi - 0.5).floor().min(8192.0) as i64);
    for i in lo..=hi {
        let c = i as f32 + 0.5;
        if walk_x {
            let y = edge.a.y + (c - edge.a.x) * d.y / d.x;
            let j = (y - 0.5).round() as i64;
            for dj in -1..=1 {
                test(i, j + dj);
            }
        } else {
            let x = edge.a.x + (c - edge.a.y) * d.x / d.y;
            let j = (x - 0.5).round() as i64;
            for dj in -1..=1 {
                test(j + dj, i);
            }
        }
    }
    out
}

/// How the centres on shared edges fared under one rule.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EdgeHits {
    /// Centres exactly on a shared edge.
    pub centres: usize,
    /// Of those, covered exactly once.
    pub once: usize,
    /// Covered twice or more (double hits).
    pub doubled: usize,
    /// Not covered at all (holes).
    pub holes: usize,
}

/// Tallies `counts` at the centres on the scene's shared edges.
pub fn edge_hits(counts: &Counts, on_edges: &[(u32, u32)]) -> EdgeHits {
    let mut hits = EdgeHits { centres: on_edges.len(), ..Default::default() };
    for &(x, y) in on_edges {
        match counts.at(x, y) {
            0 => hits.holes += 1,
            1 => hits.once += 1,
            _ => hits.doubled += 1,
        }
    }
    hits
}

/// All centres on all shared edges of the scene, without repeats.
pub fn all_centres_on_shared_edges(scene: &Scene, edges: &[SharedEdge]) -> Vec<(u32, u32)> {
    let mut all: Vec<(u32, u32)> = edges.iter().flat_map(|e| centres_on(scene, e)).collect();
    all.sort_unstable();
    all.dedup();
    all
}
