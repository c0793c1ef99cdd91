//! Binning: triangles prepared in order, a run of consecutive ones at a time, each piece
//! listed in the tiles its bounding box meets.

use std::ops::Range;

use glam::Vec3A;

use crate::raster::clip::{prepare_each, ClipVertex, ScreenMapping};
use crate::raster::coverage::PixelRect;
use crate::raster::draw::{keep_piece, DrawStats, Paths, Piece, PieceStages, RasterSettings};
use crate::raster::scan::Scan;
use crate::stages::Stages;
use crate::varyings::Varyings;

use super::TILE_ROWS;

/// Bounding boxes of at most this many pixels are scanned when binned, to drop the pieces
/// that cover no pixel centre.
const SMALL_BOX: usize = 16;

/// Triangles that any thread can fetch by their index, so that each thread of
/// [`super::clear_and_draw_threads`] prepares its own run of them.
#[derive(Clone, Copy, Debug)]
pub struct ByIndex<F> {
    /// The number of triangles.
    pub count: usize,
    /// The clip-space vertices of triangle `i`, for `i` in `0..count`.
    pub triangle: F,
}

/// The pieces of a run of consecutive triangles, as [`crate::raster::DrawScratch`] keeps a
/// draw's, with each piece's box, and per tile the run's pieces whose box meets it, in order.
///
/// Each run starts a cache line pair of its own: two threads binning neighbouring runs write
/// their vectors' lengths with every piece, and runs sharing a line made the line move from core
/// to core with each write (a Spot frame's binning took 1.27 ms of the two threads' time with
/// the runs side by side, 0.87 ms apart).
#[derive(Default)]
#[repr(align(128))]
pub(super) struct Run {
    pub(super) pieces: Vec<Piece>,
    pub(super) piece_stages: Vec<PieceStages>,
    pub(super) noperspective: Vec<[Varyings; 3]>,
    pub(super) boxes: Vec<PieceBox>,
    pub(super) bins: Vec<Vec<u32>>,
}

impl Run {
    pub(super) fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.pieces.capacity() * size_of::<Piece>()
            + self.piece_stages.capacity() * size_of::<PieceStages>()
            + self.noperspective.capacity() * size_of::<[Varyings; 3]>()
            + self.boxes.capacity() * size_of::<PieceBox>()
            + self.bins.capacity() * size_of::<Vec<u32>>()
            + self.bins.iter().map(|b| b.capacity() * size_of::<u32>()).sum::<usize>()
    }
}

/// A piece's bounding box and the NDC z of its corners.
pub(super) struct PieceBox {
    pub(super) rect: PixelRect,
    pub(super) z: Vec3A,
}

/// Runs per thread, at most, when the threads bin: one that starts late or is held up leaves
/// its share of the runs to the others.
const RUNS_PER_THREAD: usize = 4;

/// Triangles per run, at least, when there are enough.
const RUN_TRIANGLES: usize = 256;

/// The runs `count` triangles are binned in on `threads` threads.
pub(super) fn run_count(count: usize, threads: usize) -> usize {
    count.div_ceil(RUN_TRIANGLES).clamp(1, RUNS_PER_THREAD * threads.max(1))
}

/// Triangles `r·count/runs .. (r+1)·count/runs`: run `r`'s share of `count`.
pub(super) fn share(count: usize, r: usize, runs: usize) -> Range<usize> {
    r * count / runs..(r + 1) * count / runs
}

/// Adds `b`'s counts to `a`'s.
pub(super) fn add(a: &mut DrawStats, b: DrawStats) {
    // Every field named: a new count cannot be left out.
    let DrawStats {
        triangles,
        clipped,
        non_finite,
        behind_near,
        beyond_far,
        outside,
        degenerate,
        culled,
        fragments,
        shaded,
    } = b;
    a.triangles += triangles;
    a.clipped += clipped;
    a.non_finite += non_finite;
    a.behind_near += behind_near;
    a.beyond_far += beyond_far;
    a.outside += outside;
    a.degenerate += degenerate;
    a.culled += culled;
    a.fragments += fragments;
    a.shaded += shaded;
}

/// Prepares `triangles`, whose first has id `first`, in order into `run`, and lists each
/// piece in the tiles of a `size` frame that its box meets.
pub(super) fn bin<S, I>(
    stages: &S,
    settings: &RasterSettings,
    (width, height): (u32, u32),
    run: &mut Run,
    first: usize,
    triangles: I,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    let mut stats = DrawStats::default();
    let map = ScreenMapping::new(stages, width, height);
    let Paths { fast_scan, keep_stages, .. } = Paths::new(stages);
    let Run { pieces, piece_stages, noperspective, boxes, bins } = run;
    pieces.clear();
    piece_stages.clear();
    noperspective.clear();
    boxes.clear();
    let count = height.div_ceil(TILE_ROWS) as usize;
    bins.resize_with(count, Vec::new);
    bins.truncate(count);
    bins.iter_mut().for_each(Vec::clear);
    for tri in triangles {
        let id = first + stats.triangles;
        stats.triangles += 1;
        let prepared = prepare_each(&tri, &map, settings.cull, |piece| {
            let Some(rect) = piece.screen.bounding_box(width, height) else { return };
            let scan = Scan::new(&piece.screen);
            // Most pieces of a dense mesh are smaller than a pixel and cover no centre: a small
            // box is scanned here once, and such a piece never kept (it touches nothing).
            if fast_scan && rect.area() <= SMALL_BOX && !scan.covers_any(rect) {
                return;
            }
            let k = pieces.len() as u32;
            for t in rect.y0 / TILE_ROWS..=rect.y1 / TILE_ROWS {
                bins[t as usize].push(k);
            }
            let z = Vec3A::new(piece.screen.v[0].z, piece.screen.v[1].z, piece.screen.v[2].z);
            boxes.push(PieceBox { rect, z });
            keep_piece(pieces, piece_stages, noperspective, piece, scan, id, keep_stages);
        });
        stats.record(prepared);
    }
    stats
}
