//! The fast bounding-box scan: the edge functions of `coverage.rs` split into a part constant
//! along a row and a part that varies with x, the three edges as the lanes of one SIMD vector,
//! and a row's scan started near its span. It covers the same pixels with the same
//! barycentrics, bit for bit up to the sign of a zero, as [`ScreenTriangle::covers`] and
//! [`ScreenTriangle::barycentric`]; the tests below check it.

use glam::{BVec3A, BVec4A, Vec2, Vec3, Vec3A, Vec4};

use super::coverage::{Edge, PixelRect, ScreenTriangle};

/// Boxes at least this wide find where each row's span starts before testing pixels; on
/// narrower ones, testing the few pixels left of the span costs less than finding it.
const SKIP_AHEAD_WIDTH: u32 = 32;

/// The edge functions of (2.1), each already multiplied by the orientation so that interior
/// values are positive. Multiplying by ±1 is exact: the values are bit for bit those of
/// `edge_values` times the orientation, so shared edges stay watertight. A pixel's three edge
/// functions are one subtraction, one product and one more subtraction, each the same IEEE
/// operation per lane as the scalar formula.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scan {
    /// Per edge: the slope along x and y (`d.y` and `d.x`, signed) and the anchor's x and y.
    slope_x: Vec3A,
    slope_y: Vec3A,
    origin_x: Vec3A,
    origin_y: Vec3A,
    /// Per edge: whether it is a top or left edge.
    own: BVec3A,
    /// 1 / |A|: with the orientation already in the edge values, `e · (1/|A|)` is `E · (1/A)`
    /// to the bit, the barycentrics of (2.2).
    pub(crate) inv_area: f32,
}

impl Scan {
    pub(crate) fn new(t: &ScreenTriangle) -> Scan {
        let o = t.area2.signum();
        let lanes = |f: fn(Edge, f32) -> f32| Vec3A::from_array(t.edges.map(|e| f(e, o)));
        Scan {
            slope_x: lanes(|e, o| e.sign * o * e.d.y),
            slope_y: lanes(|e, o| e.sign * o * e.d.x),
            origin_x: lanes(|e, _| e.origin.x),
            origin_y: lanes(|e, _| e.origin.y),
            own: BVec3A::from_array(t.edges.map(|e| e.owns_boundary)),
            inv_area: 1.0 / t.area2.abs(),
        }
    }

    /// The part of the edge functions fixed by the row: `d.x · (p.y − a.y)`.
    #[inline]
    pub(crate) fn row(&self, y: u32) -> Vec3A {
        let py = Vec3A::splat(y as f32 + 0.5);
        self.slope_y * (py - self.origin_y)
    }

    /// (2.1) The edge functions at the centre of pixel `x` of a row: `row − d.y · (p.x − a.x)`.
    #[inline]
    pub(crate) fn at(&self, row: Vec3A, x: u32) -> Vec3A {
        let px = Vec3A::splat(x as f32 + 0.5);
        row - self.slope_x * (px - self.origin_x)
    }

    /// (2.2) The barycentrics at pixel (x, y), the same bits as the scan hands out there.
    #[cfg(test)]
    pub(crate) fn barycentric_at(&self, x: u32, y: u32) -> Vec3 {
        self.barycentric_at_centre(Vec2::new(x as f32 + 0.5, y as f32 + 0.5))
    }

    /// (2.2) The barycentrics at the pixel whose centre is `p` (a float already), the same bits
    /// as the scan hands out there.
    #[inline]
    pub(crate) fn barycentric_at_centre(&self, p: Vec2) -> Vec3 {
        let row = self.slope_y * (Vec3A::splat(p.y) - self.origin_y);
        Vec3::from((row - self.slope_x * (Vec3A::splat(p.x) - self.origin_x)) * self.inv_area)
    }

    /// A column at or left of the row's first covered pixel, to start the scan there instead
    /// of at the bounding box's left side. Each edge whose function grows with x is negative
    /// left of `px = o + row / k`; the span starts right of the largest such bound. The slack
    /// covers rounding, so the exact test still decides every pixel it could cover.
    #[inline]
    fn first_column(&self, row: Vec3A, x0: u32, x1: u32) -> u32 {
        // All three crossings at once; only the edges with k < 0 bound the span on the left.
        let crossing = self.origin_x + row / self.slope_x;
        let grows = self.slope_x.cmplt(Vec3A::ZERO);
        let bound = Vec3A::select(grows, crossing, Vec3A::NEG_INFINITY).max_element();
        if !bound.is_finite() {
            return x0;
        }
        let slack = 1.0 + bound.abs() * 1e-5;
        // Truncating a value clamped to x0 ≥ 0 is its floor: no call to `floor` on every row.
        ((bound - 0.5 - slack).max(x0 as f32) as u32).min(x1)
    }

    /// (2.3) Inside every edge, or exactly on one that is a top or left edge.
    #[inline]
    pub(crate) fn inside(&self, e: Vec3A) -> bool {
        (e.cmpgt(Vec3A::ZERO) | (self.own & e.cmpge(Vec3A::ZERO))).all()
    }

    /// Whether any pixel centre of `rect` is covered.
    pub(crate) fn covers_any(&self, rect: PixelRect) -> bool {
        (rect.y0..=rect.y1).any(|y| {
            let row = self.row(y);
            (rect.x0..=rect.x1).any(|x| self.inside(self.at(row, x)))
        })
    }

    /// The scan of [`ScreenTriangle::for_each_covered`] over the pixels of `rect`.
    #[inline]
    pub(crate) fn for_each_covered(&self, rect: PixelRect, mut f: impl FnMut(u32, u32, Vec3)) {
        let skip_ahead = rect.x1 - rect.x0 >= SKIP_AHEAD_WIDTH;
        // Half-open ranges: an inclusive one carries an end flag through every step.
        for y in rect.y0..rect.y1 + 1 {
            let row = self.row(y);
            let start = if skip_ahead { self.first_column(row, rect.x0, rect.x1) } else { rect.x0 };
            let mut entered = false;
            // The centre's x, stepped by 1: x + 0.5 is exact in f32 for any column below 2^23,
            // so the sum has the bits of `x as f32 + 0.5` without a conversion per pixel.
            let mut px = Vec3A::splat(start as f32 + 0.5);
            for x in start..rect.x1 + 1 {
                let e = row - self.slope_x * (px - self.origin_x);
                px += Vec3A::ONE;
                if self.inside(e) {
                    entered = true;
                    f(x, y, Vec3::from(e * self.inv_area));
                } else if entered {
                    // A triangle is convex: its pixels in a row are contiguous.
                    break;
                }
            }
        }
    }
}

/// Pass 1 of the reference's draw, four pixels of a row at a time: the coverage (2.3) of every
/// pixel centre of `rect` and the depth test (2.7) of each covered one. A lane holds a pixel,
/// not an edge as in [`Scan::for_each_covered`], and computes with the same IEEE operations in
/// the same order, so the pixels, depths and outcomes are that scan's with the scalar depth
/// step, to the bit; `tests/rasterizer.rs` and the tests below compare them.
pub(crate) struct DepthPass<'b> {
    /// NDC z of the buffers' pixels and the id of the piece that is winning each.
    pub(crate) depth: &'b mut [f32],
    pub(crate) ids: &'b mut [i32],
    /// The index in the buffers of pixel (0, `row0`), and the frame's width: pixel (x, y) is
    /// at `(y − row0) · width + x`.
    pub(crate) row0: u32,
    pub(crate) width: usize,
}

impl DepthPass<'_> {
    /// Tests the covered pixels of `rect` against the stored depths: where a pixel's NDC depth
    /// (3.4) `α·z0 + β·z1 + γ·z2` (clamped to [−1, 1]) is smaller, it is stored with id `won`.
    /// The number of covered pixels (fragments).
    #[inline]
    pub(crate) fn run(&mut self, scan: &Scan, rect: PixelRect, z: Vec3, won: i32) -> usize {
        let lanes = Vec4::new(0.5, 1.5, 2.5, 3.5);
        let edge = |v: Vec3A| v.to_array().map(Vec4::splat);
        let (k, o) = (edge(scan.slope_x), edge(scan.origin_x));
        let own = scan.own.bitmask();
        let own = [0, 1, 2].map(|e| BVec4A::splat(own & (1 << e) != 0));
        let (inv_area, z) = (Vec4::splat(scan.inv_area), [z.x, z.y, z.z].map(Vec4::splat));
        let last = Vec4::splat(rect.x1 as f32 + 0.5);
        let (row0, width) = (self.row0, self.width);
        // Four pixels from column x of a row whose edge values at x = 0 are `r`: the covered
        // lanes tested and stored; their number.
        let mut four = |r: &[Vec4; 3], base: usize, x: u32| {
            // x + 0.5 … x + 3.5, exact in f32: the bits of the scan's stepped centres.
            let px = Vec4::splat(x as f32) + lanes;
            // (2.1) per edge, four pixels: `row − d.y · (p.x − a.x)`, as the scan.
            let e = [0, 1, 2].map(|i| r[i] - k[i] * (px - o[i]));
            // (2.3) inside every edge, or exactly on a top or left one.
            let inside = |i: usize| e[i].cmpgt(Vec4::ZERO) | (own[i] & e[i].cmpge(Vec4::ZERO));
            let covered = inside(0) & inside(1) & inside(2) & px.cmple(last);
            let bits = covered.bitmask();
            // (2.2) the barycentrics, then (3.4) z = α·z0 + β·z1 + γ·z2 as `Vec3::dot`.
            let b = e.map(|e| e * inv_area);
            let z_ndc = (b[0] * z[0] + b[1] * z[1]) + b[2] * z[2];
            // `f32::clamp`'s two comparisons, lane by lane.
            let z_ndc = Vec4::select(z_ndc.cmplt(Vec4::NEG_ONE), Vec4::NEG_ONE, z_ndc);
            let z_ndc = Vec4::select(z_ndc.cmpgt(Vec4::ONE), Vec4::ONE, z_ndc);
            self.test(base + x as usize, covered, bits, z_ndc, won);
            bits
        };
        let mut fragments = 0;
        if rect.x1 - rect.x0 < SKIP_AHEAD_WIDTH {
            // A narrow box (most of a mesh's): every group of four of every row, with no
            // branch on what they cover, which a predictor could not guess.
            for y in rect.y0..rect.y1 + 1 {
                let r = edge(scan.row(y));
                let base = (y - row0) as usize * width;
                for x in (rect.x0..rect.x1 + 1).step_by(4) {
                    fragments += four(&r, base, x).count_ones() as usize;
                }
            }
            return fragments;
        }
        for y in rect.y0..rect.y1 + 1 {
            let row = scan.row(y);
            let r = edge(row);
            let base = (y - row0) as usize * width;
            let mut entered = false;
            for x in (scan.first_column(row, rect.x0, rect.x1)..rect.x1 + 1).step_by(4) {
                let bits = four(&r, base, x);
                if bits != 0 {
                    entered = true;
                    fragments += bits.count_ones() as usize;
                } else if entered {
                    // A triangle is convex: its pixels in a row are contiguous.
                    break;
                }
            }
        }
        fragments
    }

    /// (2.7) The depth test of four pixels from index `i`, the lanes in `covered` (`bits`).
    #[inline(always)]
    fn test(&mut self, i: usize, covered: BVec4A, bits: u32, z_ndc: Vec4, won: i32) {
        if let (Some(depth), Some(ids)) = (self.depth.get_mut(i..i + 4), self.ids.get_mut(i..i + 4)) {
            let stored = Vec4::from_slice(depth);
            // z < z_buf: nearer than what is stored; a tie keeps the stored fragment.
            let passed = z_ndc.cmplt(stored) & covered;
            Vec4::select(passed, z_ndc, stored).write_to_slice(depth);
            // The ids selected the same way, as the bits of floats: a select is a bitwise
            // and/or, and no branch per lane (whose outcome a predictor cannot guess).
            let as_floats =
                |ids: &[i32]| Vec4::from_array([0, 1, 2, 3].map(|l| f32::from_bits(ids[l] as u32)));
            let ids_now = Vec4::select(passed, Vec4::splat(f32::from_bits(won as u32)), as_floats(ids));
            ids.copy_from_slice(&ids_now.to_array().map(|f| f.to_bits() as i32));
        } else {
            // The last pixels of the buffers: lane by lane.
            let z_ndc = z_ndc.to_array();
            for lane in (0..4).filter(|lane| bits & (1 << lane) != 0) {
                if z_ndc[lane] < self.depth[i + lane] {
                    self.depth[i + lane] = z_ndc[lane];
                    self.ids[i + lane] = won;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::coverage::pixel_centre;

    /// The bits of `v`, with −0 read as +0: on an edge the scan's `row − k·x` gives +0 where
    /// the readable `sign·(…)` gives −0, the same number.
    fn bits(v: Vec3) -> [u32; 3] {
        (v + Vec3::ZERO).to_array().map(f32::to_bits)
    }

    /// A small deterministic generator, so the test needs no crate and fails the same way.
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f32 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// Triangles of both windings on a 48×40 grid: random ones, slivers, and ones whose edges
    /// run through pixel centres (where the top-left rule decides).
    fn triangles() -> Vec<ScreenTriangle> {
        let mut rng = Lcg(7);
        let mut out = Vec::new();
        for k in 0..400 {
            let mut p = || Vec2::new(rng.next() * 60.0 - 6.0, rng.next() * 52.0 - 6.0);
            let mut tri = [p(), p(), p()];
            if k % 3 == 0 {
                // Snap to pixel centres: many centres lie exactly on edges.
                tri = tri.map(|v| (v - 0.5).round() + 0.5);
            }
            if k % 7 == 0 {
                tri[2] = tri[0] + (tri[1] - tri[0]) * 0.5 + Vec2::new(0.01, -0.02);
            }
            if let Some(t) = ScreenTriangle::flat(tri) {
                out.push(t);
            }
        }
        out
    }

    #[test]
    fn the_scan_covers_the_same_pixels_with_the_same_barycentrics_as_the_readable_test() {
        let (w, h) = (48, 40);
        let mut compared = 0;
        for t in triangles() {
            let mut scanned = Vec::new();
            t.for_each_covered(w, h, |x, y, b| scanned.push((x, y, bits(b))));
            let mut readable = Vec::new();
            if let Some(r) = t.bounding_box(w, h) {
                for y in r.y0..=r.y1 {
                    for x in r.x0..=r.x1 {
                        let p = pixel_centre(x, y);
                        if t.covers(p) {
                            readable.push((x, y, bits(t.barycentric(p))));
                        }
                    }
                }
            }
            compared += readable.len();
            assert_eq!(scanned, readable, "triangle {:?}", t.points());
        }
        assert!(compared > 10_000, "only {compared} covered pixels compared");
    }

    #[test]
    fn the_four_wide_depth_pass_stores_the_depths_and_ids_of_the_scan_and_the_scalar_test() {
        let (w, h) = (48u32, 40u32);
        let n = (w * h) as usize;
        let mut rng = Lcg(11);
        // Stored depths with ties: a coarse grid of values the triangles' depths also take.
        let stored: Vec<f32> = (0..n).map(|_| (rng.next() * 8.0).floor() / 4.0 - 1.0).collect();
        let (mut passed, mut lost, mut tails) = (0, 0, 0);
        for (k, t) in triangles().into_iter().enumerate() {
            let Some(rect) = t.bounding_box(w, h) else { continue };
            let scan = Scan::new(&t);
            // Corner depths on the same grid, some beyond [−1, 1] (clamped).
            let z = Vec3::new(rng.next(), rng.next(), rng.next()) * 2.5 - Vec3::splat(1.25);
            let z = (z * 4.0).round() / 4.0;
            let won = -2 - k as i32;
            let (mut depth, mut ids) = (stored.clone(), vec![-1; n]);
            let mut fragments = 0;
            scan.for_each_covered(rect, |x, y, b| {
                fragments += 1;
                let i = (y * w + x) as usize;
                let z_ndc = b.dot(z).clamp(-1.0, 1.0);
                if z_ndc < depth[i] {
                    depth[i] = z_ndc;
                    ids[i] = won;
                }
            });
            let (mut depth4, mut ids4) = (stored.clone(), vec![-1; n]);
            let mut pass = DepthPass { depth: &mut depth4, ids: &mut ids4, row0: 0, width: w as usize };
            assert_eq!(pass.run(&scan, rect, z, won), fragments, "triangle {k}: fragments");
            let depth_bits = |d: &[f32]| d.iter().map(|z| z.to_bits()).collect::<Vec<_>>();
            assert_eq!(depth_bits(&depth4), depth_bits(&depth), "triangle {k}: depths");
            assert_eq!(ids4, ids, "triangle {k}: ids");
            passed += ids.iter().filter(|&&i| i == won).count();
            lost += fragments - ids.iter().filter(|&&i| i == won).count();
            tails += (rect.y1 == h - 1 && rect.x1 + 4 > w) as usize;
        }
        // Both outcomes of the test, and the lane-by-lane end of the buffers, were exercised.
        assert!(passed > 2000 && lost > 2000, "passed {passed}, lost {lost}");
        assert!(tails > 3, "only {tails} triangles reach the buffers' last pixels");
    }

    #[test]
    fn centres_stepped_by_one_have_the_bits_of_converted_ones() {
        // The scan and pass 2 step a row's centre x by 1 instead of converting every column.
        let mut px = 0.5f32;
        for x in 0..(1u32 << 16) {
            assert_eq!(px.to_bits(), (x as f32 + 0.5).to_bits(), "column {x}");
            px += 1.0;
        }
    }

    #[test]
    fn barycentric_at_is_the_bits_the_scan_hands_out() {
        for t in triangles().into_iter().take(50) {
            let scan = Scan::new(&t);
            t.for_each_covered(48, 40, |x, y, b| {
                assert_eq!(
                    scan.barycentric_at(x, y).to_array().map(f32::to_bits),
                    b.to_array().map(f32::to_bits)
                );
            });
        }
    }
}
