//! Runs binned side by side list the same pieces, in the same order and in the same tiles, as
//! one run of all the triangles.

use glam::{Vec3, Vec4};

use super::bin::{add, bin, run_count, share, Run};
use crate::raster::{ClipVertex, Cull, DrawStats, RasterSettings, TILE_ROWS};
use crate::stages::Reference;
use crate::varyings::Varyings;

const SIZE: (u32, u32) = (97, 83);

/// `n` triangles of random clip-space corners: most in view, some across the near plane
/// (clipped into several pieces), some beyond it, behind the eye or degenerate.
fn triangles(n: usize) -> Vec<[ClipVertex; 3]> {
    let mut seed = 2024u64;
    let mut next = move |lo: f32, hi: f32| {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (seed >> 40) as f32 / (1u64 << 24) as f32 * (hi - lo)
    };
    let mut vertex = |k: usize| {
        let w = next(0.2, 3.0);
        let p_clip = Vec4::new(next(-1.3, 1.3) * w, next(-1.3, 1.3) * w, next(-1.4, 1.1) * w, w);
        let varyings = Varyings { attr: Vec4::new(k as f32, next(0.0, 1.0), 0.0, 0.0), ..Default::default() };
        ClipVertex { p_clip, varyings }
    };
    (0..n)
        .map(|k| {
            let mut t = [vertex(k), vertex(k), vertex(k)];
            match k % 17 {
                // Degenerate: two corners the same.
                5 => t[2] = t[1],
                // Behind the eye.
                11 => t.iter_mut().for_each(|v| v.p_clip.w = -1.0),
                _ => {}
            }
            t
        })
        .collect()
}

/// What binning made of `runs` as one list: per piece its triangle, box, NDC z and 1/w (as
/// bits), and per tile the pieces counted over all runs in order; and the runs' counts.
#[allow(clippy::type_complexity)]
fn listed(runs: &[Run]) -> (Vec<(usize, [u32; 4], [u32; 3], [u32; 3])>, Vec<Vec<usize>>, bool) {
    let tiles = SIZE.1.div_ceil(TILE_ROWS) as usize;
    let mut pieces = Vec::new();
    let mut bins = vec![Vec::new(); tiles];
    let mut own_noperspective = false;
    for run in runs {
        let first = pieces.len();
        assert_eq!(run.bins.len(), tiles, "every run has a list per tile");
        for (piece, b) in run.pieces.iter().zip(&run.boxes) {
            let r = b.rect;
            let bits = |v: Vec3| v.to_array().map(f32::to_bits);
            pieces.push((piece.triangle, [r.x0, r.y0, r.x1, r.y1], bits(b.z.into()), bits(piece.inv_w)));
            own_noperspective |= piece.noperspective != crate::raster::draw::SAME;
        }
        for (t, bin) in run.bins.iter().enumerate() {
            bins[t].extend(bin.iter().map(|&k| first + k as usize));
        }
    }
    (pieces, bins, own_noperspective)
}

fn binned(tris: &[[ClipVertex; 3]], runs: usize) -> (Vec<Run>, DrawStats) {
    let settings = RasterSettings { cull: Cull::None, ..Default::default() };
    let mut all = DrawStats::default();
    let mut out: Vec<Run> = (0..runs).map(|_| Run::default()).collect();
    for (r, run) in out.iter_mut().enumerate() {
        let share = share(tris.len(), r, runs);
        let stats = bin(&Reference, &settings, SIZE, run, share.start, tris[share].iter().copied());
        add(&mut all, stats);
    }
    (out, all)
}

#[test]
fn runs_binned_side_by_side_list_the_pieces_of_one_run_in_the_same_order() {
    let tris = triangles(600);
    let (one, one_stats) = binned(&tris, 1);
    let (pieces, bins, own_noperspective) = listed(&one);
    assert!(one_stats.clipped > 20, "some triangles are clipped: {one_stats:?}");
    assert!(one_stats.degenerate > 0 && one_stats.behind_near > 0, "some are skipped: {one_stats:?}");
    assert!(own_noperspective, "some pieces have a vertex made by clipping");
    assert!(pieces.len() > 400, "{} pieces", pieces.len());
    // A triangle cut into several pieces lists them one after the other.
    assert!(pieces.windows(2).any(|p| p[0].0 == p[1].0), "a triangle with two pieces");
    for runs in [2, 3, 7] {
        let (side_by_side, stats) = binned(&tris, runs);
        assert_eq!(stats, one_stats, "{runs} runs");
        let listed = listed(&side_by_side);
        assert_eq!(listed.0, pieces, "{runs} runs: the pieces");
        assert_eq!(listed.1, bins, "{runs} runs: the tiles' lists");
    }
    // Fewer triangles than runs: some runs are empty, and the lists the same.
    let few = &tris[..4];
    let (one, one_stats) = binned(few, 1);
    let (few_runs, stats) = binned(few, 7);
    assert!(few_runs.iter().filter(|r| r.pieces.is_empty()).count() >= 3, "empty runs");
    assert_eq!(stats, one_stats);
    assert_eq!(listed(&few_runs).0, listed(&one).0);
    assert_eq!(listed(&few_runs).1, listed(&one).1);
}

#[test]
fn the_shares_of_the_triangles_are_consecutive_and_cover_them_all() {
    for (count, runs) in [(0, 2), (1, 2), (3, 7), (5856, 2), (5857, 3), (100, 7)] {
        let shares: Vec<_> = (0..runs).map(|r| share(count, r, runs)).collect();
        assert_eq!(shares[0].start, 0);
        assert_eq!(shares[runs - 1].end, count);
        assert!(shares.windows(2).all(|s| s[0].end == s[1].start), "{count} in {runs}: {shares:?}");
        let (min, max) = (shares.iter().map(|s| s.len()).min(), shares.iter().map(|s| s.len()).max());
        assert!(max.unwrap() - min.unwrap() <= 1, "{count} in {runs}: even shares {shares:?}");
    }
}

#[test]
fn a_few_runs_per_thread_of_at_least_256_triangles_each() {
    // Spot on two threads: 8 runs of 732 triangles.
    assert_eq!(run_count(5856, 2), 8);
    assert_eq!(share(5856, 7, 8), 5124..5856);
    assert_eq!(run_count(1_000_000, 7), 28);
    // Fewer triangles than threads, and none: one run.
    assert_eq!(run_count(3, 7), 1);
    assert_eq!(run_count(0, 2), 1);
    assert_eq!(run_count(900, 7), 4);
}
