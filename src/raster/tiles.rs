//! The draw in tiles, on several threads: the same two passes as [`draw_with`], with the frame
//! cut into tiles of [`TILE_ROWS`] rows. Every triangle is prepared once, in order, and its
//! piece listed in the tiles its bounding box meets (binning); then each tile, on whichever
//! thread takes it next, runs pass 1 (coverage and the depth test) over its own pieces in
//! triangle order and pass 2 (shading) over its own pixels.
//!
//! A pixel belongs to one tile, and there it meets the same fragments in the same order as in
//! [`draw_with`], with the same bits: so the depth test, its ties, the ids, the counts and the
//! colours are the same for every number of threads.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use glam::{Vec3, Vec3A};

use super::clip::{prepare_each, ClipVertex, ScreenMapping};
use super::coverage::PixelRect;
use super::draw::{
    depth_step, draw_with, keep_piece, winning, winning_piece, At, Coverage, DrawScratch, DrawStats,
    Fragment, Paths, Piece, PieceStages, RasterSettings,
};
use super::scan::Scan;
use crate::framebuffer::{Colour, Framebuffer};
use crate::stages::Stages;
use crate::varyings::{Interpolation, Varyings};

/// The rows of one tile: a tile is a band the width of the frame, so that its pixels are one
/// contiguous run of every buffer.
pub const TILE_ROWS: u32 = 16;

/// Bounding boxes of at most this many pixels are scanned when binned, to drop the pieces
/// that cover no pixel centre.
const SMALL_BOX: usize = 16;

/// What the tiled draw keeps between frames besides [`DrawScratch`]'s pieces.
#[derive(Default)]
pub(crate) struct TileScratch {
    /// Per piece, what pass 1 needs that [`Piece`] does not keep.
    boxes: Vec<PieceBox>,
    /// Per tile, the pieces whose bounding box meets it, in draw order.
    bins: Vec<Vec<u32>>,
}

impl TileScratch {
    /// The bytes its buffers hold (their capacity).
    pub(crate) fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.boxes.capacity() * size_of::<PieceBox>()
            + self.bins.capacity() * size_of::<Vec<u32>>()
            + self.bins.iter().map(|b| b.capacity() * size_of::<u32>()).sum::<usize>()
    }
}

/// A piece's bounding box and the NDC z of its corners.
struct PieceBox {
    rect: PixelRect,
    z: Vec3A,
}

/// The number of threads to draw with: `$TUTOR_THREADS` when it is a positive number, else
/// every core the system offers (one on a target without threads).
pub fn default_threads() -> usize {
    let from_env = std::env::var("TUTOR_THREADS").ok().and_then(|s| s.trim().parse::<usize>().ok());
    match from_env {
        Some(n) if n > 0 => n,
        _ => std::thread::available_parallelism().map_or(1, |n| n.get()),
    }
}

/// [`draw_with`] on `threads` threads: the same image, depth, ids and counts for every number
/// of threads. The shader must be callable from several threads at once (`Fn + Sync`); with
/// one thread, or on wasm32, this is [`draw_with`].
pub fn draw_threads<S, I, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    threads: usize,
    shade: impl Fn(&Fragment) -> Vec3 + Sync,
) -> DrawStats
where
    S: Stages + Sync + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    C: Colour,
{
    if threads <= 1 || cfg!(target_arch = "wasm32") {
        // The shader straight into the one-thread draw, so that it inlines as it always did.
        return draw_with(stages, fb, scratch, triangles, settings, shade);
    }
    // A Vec of a zero-sized type holds any length without allocating.
    let mut nothing = vec![(); fb.depth.len()];
    draw_threads_keeping(stages, fb, scratch, triangles, settings, threads, &mut nothing, |f| (shade(f), ()))
}

/// [`draw_threads`] whose shader also hands back a value to keep at its pixel, written to
/// `kept` at the framebuffer's index of the pixel (`y · width + x`, y up).
#[allow(clippy::too_many_arguments)]
pub fn draw_threads_keeping<S, I, T, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    threads: usize,
    kept: &mut [T],
    shade: impl Fn(&Fragment) -> (Vec3, T) + Sync,
) -> DrawStats
where
    S: Stages + Sync + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    T: Send,
    C: Colour,
{
    assert_eq!(kept.len(), fb.depth.len(), "one kept value per pixel");
    // The browser build has no threads to spawn.
    let threads = if cfg!(target_arch = "wasm32") { 1 } else { threads.max(1) };
    let width = fb.width as usize;
    if threads == 1 || fb.height <= TILE_ROWS {
        return draw_with(stages, fb, scratch, triangles, settings, |frag| {
            let (colour, value) = shade(frag);
            kept[frag.y as usize * width + frag.x as usize] = value;
            colour
        });
    }
    // The tiles do not say where they drew: a frame after this one clears everything.
    scratch.drawn = super::draw::Drawn::Unknown;
    let mut stats = bin(stages, fb, scratch, triangles, settings);
    let DrawScratch { pieces, piece_stages, noperspective, tiles, .. } = scratch;
    let shared = Shared {
        stages,
        paths: Paths::new(stages),
        mode: settings.interpolation,
        pieces,
        piece_stages,
        noperspective,
        boxes: &tiles.boxes,
        width: fb.width,
        shade: &shade,
    };
    // Each tile's rows of every buffer, behind a lock its one thread takes.
    let rows = TILE_ROWS as usize * width;
    let jobs: Vec<Mutex<Tile<T, C>>> = fb
        .depth
        .chunks_mut(rows)
        .zip(fb.id.chunks_mut(rows))
        .zip(fb.color.chunks_mut(rows))
        .zip(kept.chunks_mut(rows))
        .zip(&tiles.bins)
        .enumerate()
        .map(|(t, ((((depth, id), color), kept), bin))| {
            let y0 = t as u32 * TILE_ROWS;
            Mutex::new(Tile { y0, depth, id, color, kept, bin })
        })
        .collect();
    let next = AtomicUsize::new(0);
    let work = || {
        let mut counts = (0, 0);
        while let Some(job) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
            let (fragments, shaded) = shared.tile(&mut job.lock().expect("a tile's lock"));
            counts = (counts.0 + fragments, counts.1 + shaded);
        }
        counts
    };
    let (fragments, shaded) = std::thread::scope(|s| {
        let helpers: Vec<_> = (1..threads).map(|_| s.spawn(work)).collect();
        let mut counts = work();
        for helper in helpers {
            let (f, s) = helper.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            counts = (counts.0 + f, counts.1 + s);
        }
        counts
    });
    stats.fragments = fragments;
    stats.shaded = shaded;
    stats
}

/// Prepares every triangle in order and lists each piece in the tiles its box meets.
fn bin<S, I, C>(
    stages: &S,
    fb: &Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    let mut stats = DrawStats::default();
    let (width, height) = (fb.width, fb.height);
    let map = ScreenMapping::new(stages, width, height);
    let Paths { fast_scan, keep_stages, .. } = Paths::new(stages);
    let DrawScratch { pieces, piece_stages, noperspective, tiles, .. } = scratch;
    let TileScratch { boxes, bins } = tiles;
    pieces.clear();
    piece_stages.clear();
    noperspective.clear();
    boxes.clear();
    let count = height.div_ceil(TILE_ROWS) as usize;
    bins.resize_with(count, Vec::new);
    bins.truncate(count);
    bins.iter_mut().for_each(Vec::clear);
    for tri in triangles {
        let id = stats.triangles;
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

/// One tile's rows of the framebuffer and the kept values; index `(y − y0) · width + x`.
struct Tile<'a, T, C> {
    y0: u32,
    depth: &'a mut [f32],
    id: &'a mut [i32],
    color: &'a mut [C],
    kept: &'a mut [T],
    bin: &'a [u32],
}

/// What every tile reads: the stages, the pieces and the shader.
struct Shared<'a, S: ?Sized, F> {
    stages: &'a S,
    paths: Paths,
    mode: Interpolation,
    pieces: &'a [Piece],
    piece_stages: &'a [PieceStages],
    noperspective: &'a [[Varyings; 3]],
    boxes: &'a [PieceBox],
    width: u32,
    shade: &'a F,
}

impl<S, F, T> Shared<'_, S, F>
where
    S: Stages + ?Sized,
    F: Fn(&Fragment) -> (Vec3, T),
{
    /// Both passes over one tile: its fragments and its shaded pixels.
    fn tile<C: Colour>(&self, tile: &mut Tile<T, C>) -> (usize, usize) {
        let (stages, width) = (self.stages, self.width);
        let rows = (tile.depth.len() / width as usize) as u32;
        let (y0, y1) = (tile.y0, tile.y0 + rows - 1);
        let index = |x: u32, y: u32| ((y - y0) * width + x) as usize;
        let mut fragments = 0;
        let mut touched: Option<PixelRect> = None;
        // Pass 1: visibility, the tile's pieces in draw order.
        for &k in tile.bin {
            let (piece, b) = (&self.pieces[k as usize], &self.boxes[k as usize]);
            let rect = PixelRect { y0: b.rect.y0.max(y0), y1: b.rect.y1.min(y1), ..b.rect };
            touched = Some(touched.map_or(rect, |t| t.union(&rect)));
            let coverage = if self.paths.fast_scan {
                Coverage::Scan(piece.scan)
            } else {
                Coverage::Stages(stages, self.piece_stages[k as usize].points)
            };
            let (z, won) = (Vec3::from(b.z), winning(k));
            coverage.for_each_covered(rect, |x, y, bary_screen| {
                fragments += 1;
                let i = index(x, y);
                if depth_step(stages, bary_screen, z, &mut tile.depth[i]).passed {
                    tile.id[i] = won;
                }
            });
        }
        // Pass 2: shading, once per covered pixel of the tile.
        let Some(rect) = touched else { return (fragments, 0) };
        let mut shaded = 0;
        for y in rect.y0..=rect.y1 {
            for x in rect.x0..=rect.x1 {
                let i = index(x, y);
                let Some(k) = winning_piece(tile.id[i]) else { continue };
                let Some(piece) = self.pieces.get(k) else { continue };
                tile.id[i] = piece.triangle as i32;
                let own = self.paths.keep_stages.then(|| &self.piece_stages[k]);
                let fragment = self.paths.fragment(
                    stages,
                    self.mode,
                    piece,
                    self.noperspective,
                    own,
                    At::new(x, y),
                    tile.depth[i],
                );
                let (colour, value) = (self.shade)(&fragment);
                tile.color[i] = C::store(colour);
                tile.kept[i] = value;
                shaded += 1;
            }
        }
        (fragments, shaded)
    }
}
