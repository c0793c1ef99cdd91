//! The draw in tiles, on several threads: the same two passes as [`draw_with`], with the frame
//! cut into tiles of [`TILE_ROWS`] rows. The triangles are prepared in runs of consecutive
//! triangles, and each piece is listed in the tiles its bounding box meets (binning): one run
//! for triangles that come one by one ([`draw_threads`]); for triangles fetched by index
//! ([`clear_and_draw_threads`]) a few runs per thread, each binned by whichever thread takes it
//! next. When all are binned, each tile, on whichever thread takes it next, runs pass 1
//! (coverage and the depth test) over its pieces of every run, the runs in triangle order, and
//! pass 2 (shading) over its own pixels, four fragments at a time for a shader that shades four
//! at once ([`FragmentShader::FOUR_AT_ONCE`]).
//!
//! A pixel belongs to one tile, and there it meets the same fragments in the same order as in
//! [`draw_with`], with the same bits: so the depth test, its ties, the ids, the counts and the
//! colours are the same for every number of threads.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, OnceLock};

use glam::Vec3;

use super::clip::ClipVertex;
use super::coverage::{pixel_centre, PixelRect};
use super::draw::{
    depth_step, draw_with, winning, winning_piece, At, Coverage, DrawScratch, DrawStats, Drawn, Fragment,
    Paths, RasterSettings, Waiting,
};
use super::scan::DepthPass;
use crate::framebuffer::{Colour, Framebuffer};
use crate::stages::Stages;
use crate::varyings::Interpolation;

mod bin;

pub use bin::ByIndex;
use bin::{add, bin, run_count, share, Run};

/// The rows of one tile: a tile is a band the width of the frame, so that its pixels are one
/// contiguous run of every buffer.
pub const TILE_ROWS: u32 = 16;

/// A shader the tiles call once per shaded pixel, or four pixels at once when it says it can
/// shade four fragments in the time of fewer than four. Any `Fn(&Fragment) -> (Vec3, T)` is one,
/// a pixel at a time.
pub trait FragmentShader: Sync {
    /// What the shader keeps at its pixel besides the colour.
    type Kept: Send;
    /// Whether the tiles hand [`FragmentShader::shade4`] four fragments at a time.
    const FOUR_AT_ONCE: bool = false;
    /// The colour of `fragment` and the value kept at its pixel.
    fn shade(&self, fragment: &Fragment) -> (Vec3, Self::Kept);
    /// [`FragmentShader::shade`] of four fragments, to the bit, in any way.
    #[inline]
    fn shade4(&self, fragments: &[Fragment; 4]) -> [(Vec3, Self::Kept); 4] {
        fragments.each_ref().map(|f| self.shade(f))
    }
}

impl<T: Send, F: Fn(&Fragment) -> (Vec3, T) + Sync> FragmentShader for F {
    type Kept = T;
    #[inline(always)]
    fn shade(&self, fragment: &Fragment) -> (Vec3, T) {
        self(fragment)
    }
}

/// What the tiled draw keeps between frames: the memory of each [`Run`].
#[derive(Default)]
pub(crate) struct TileScratch {
    runs: Vec<Run>,
}

impl TileScratch {
    /// The bytes its buffers hold (their capacity).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.runs.capacity() * std::mem::size_of::<Run>()
            + self.runs.iter().map(Run::heap_bytes).sum::<usize>()
    }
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
/// `kept` at the framebuffer's index of the pixel (`y · width + x`, y up). The triangles come
/// one by one, so they are prepared on one thread; [`clear_and_draw_threads`] prepares them on
/// all.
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
    scratch.drawn = Drawn::Unknown;
    let runs = &mut scratch.tiles.runs;
    if runs.is_empty() {
        runs.push(Run::default());
    }
    let stats = bin(stages, settings, (fb.width, fb.height), &mut runs[0], 0, triangles);
    let draw = Draw { stages, settings, threads, start: Start::AsItIs };
    let binned: Binning<fn(usize) -> [ClipVertex; 3]> = Binning::Done(stats);
    tiled(draw, fb, &mut scratch.tiles, binned, kept, &shade).0
}

/// Clears `fb` ([`Framebuffer::clear`]) and draws `triangles` on `threads` threads as
/// [`draw_threads`] does, with the same bits; the threads also prepare the triangles, a run of
/// consecutive ones at a time, and clear the frame, each tile just before drawing it.
pub fn clear_and_draw_threads<S, F, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: ByIndex<F>,
    settings: &RasterSettings,
    threads: usize,
    shade: impl Fn(&Fragment) -> Vec3 + Sync,
) -> DrawStats
where
    S: Stages + Sync + ?Sized,
    F: Fn(usize) -> [ClipVertex; 3] + Sync,
    C: Colour,
{
    // Whatever `fb` holds, all of it is cleared.
    scratch.drawn = Drawn::Unknown;
    redraw_threads(stages, fb, scratch, triangles, settings, threads, move |f: &Fragment| (shade(f), ()))
}

/// [`clear_and_draw_threads`] into the framebuffer the last draw with `scratch` drew into, blank
/// before that draw: only what that draw wrote ([`DrawScratch::drawn`]) is cleared.
pub(crate) fn redraw_threads<S, F, C, G>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: ByIndex<F>,
    settings: &RasterSettings,
    threads: usize,
    shade: G,
) -> DrawStats
where
    S: Stages + Sync + ?Sized,
    F: Fn(usize) -> [ClipVertex; 3] + Sync,
    C: Colour,
    G: FragmentShader<Kept = ()>,
{
    let threads = if cfg!(target_arch = "wasm32") { 1 } else { threads.max(1) };
    if threads == 1 || fb.height <= TILE_ROWS {
        scratch.clear_drawn(fb);
        let each = (0..triangles.count).map(&triangles.triangle);
        return draw_with(stages, fb, scratch, each, settings, |f| shade.shade(f).0);
    }
    // Where the frame before drew, to clear; until this draw is done, it may write anywhere.
    let before = std::mem::take(&mut scratch.drawn);
    let draw = Draw { stages, settings, threads, start: Start::Clear(before) };
    let mut nothing = vec![(); fb.depth.len()];
    let (stats, touched) =
        tiled(draw, fb, &mut scratch.tiles, Binning::Parallel(triangles), &mut nothing, &shade);
    scratch.drawn = Drawn::from(touched);
    stats
}

/// What a tiled draw is asked: the stages, the settings, the threads and the tiles' start.
struct Draw<'a, S: ?Sized> {
    stages: &'a S,
    settings: &'a RasterSettings,
    threads: usize,
    start: Start,
}

/// What a tile holds before its pass 1.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Start {
    /// The framebuffer as it is.
    AsItIs,
    /// Its rows cleared, as [`Framebuffer::clear`] clears them, where the last draw into the
    /// framebuffer (otherwise blank) drew: [`DrawScratch::clear_drawn`], a tile at a time.
    Clear(Drawn),
}

/// Where the tiled draw's pieces come from.
enum Binning<F> {
    /// The first run, already binned, with the counts of its triangles.
    Done(DrawStats),
    /// Runs of these triangles, each binned by the thread that takes it.
    Parallel(ByIndex<F>),
}

/// The tiles of `fb` drawn on `draw.threads` threads (at least 2) from the pieces of `binning`,
/// and the pixels the pieces' bounding boxes cover.
fn tiled<S, F, T, C, G>(
    draw: Draw<S>,
    fb: &mut Framebuffer<C>,
    tiles: &mut TileScratch,
    binning: Binning<F>,
    kept: &mut [T],
    shade: &G,
) -> (DrawStats, Option<PixelRect>)
where
    S: Stages + Sync + ?Sized,
    F: Fn(usize) -> [ClipVertex; 3] + Sync,
    T: Send,
    C: Colour,
    G: FragmentShader<Kept = T>,
{
    let Draw { stages, settings, threads, start } = draw;
    let size = (fb.width, fb.height);
    let (count, mut stats) = match &binning {
        Binning::Done(stats) => (1, *stats),
        Binning::Parallel(triangles) => (run_count(triangles.count, threads), DrawStats::default()),
    };
    if tiles.runs.len() < count {
        tiles.runs.resize_with(count, Run::default);
    }
    // Each tile's rows of every buffer, behind a lock its one thread takes.
    let rows = TILE_ROWS as usize * fb.width as usize;
    let jobs: Vec<Mutex<Tile<T, C>>> = fb
        .depth
        .chunks_mut(rows)
        .zip(fb.id.chunks_mut(rows))
        .zip(fb.color.chunks_mut(rows))
        .zip(kept.chunks_mut(rows))
        .enumerate()
        .map(|(index, (((depth, id), color), kept))| Mutex::new(Tile { index, depth, id, color, kept }))
        .collect();
    let next_tile = AtomicUsize::new(0);
    // Each run once binned; before that, its memory, for the thread that takes it to bin.
    let binned: Vec<OnceLock<&Run>> = (0..count).map(|_| OnceLock::new()).collect();
    let mut memory = tiles.runs[..count].iter_mut();
    let free: Vec<Mutex<Option<&mut Run>>> = match &binning {
        Binning::Done(_) => {
            let run = memory.next().expect("the first run");
            binned[0].set(run).unwrap_or_else(|_| unreachable!("a new lock"));
            Vec::new()
        }
        Binning::Parallel(_) => memory.map(|run| Mutex::new(Some(run))).collect(),
    };
    let next_run = AtomicUsize::new(0);
    let progress = Progress::new(count, count - free.len());
    // The runs in order and the number of pieces before each, once all are binned.
    // And the tiles in the order they are taken: the most pieces first, so that the last ones
    // taken are short and the threads finish together (each tile's pixels are its own: any
    // order gives the same bits).
    let lists: OnceLock<(Vec<&Run>, Vec<u32>, Vec<usize>)> = OnceLock::new();
    let work = || {
        let mut counts = Counts::default();
        if let Binning::Parallel(triangles) = &binning {
            // The runs in turn, whichever thread is free: one that starts late bins fewer.
            loop {
                let r = next_run.fetch_add(1, Ordering::Relaxed);
                let Some(slot) = free.get(r) else { break };
                let run = slot.lock().expect("a run's lock").take().expect("a run is taken once");
                let share = share(triangles.count, r, count);
                let each = share.clone().map(&triangles.triangle);
                let prepared =
                    catch_unwind(AssertUnwindSafe(|| bin(stages, settings, size, run, share.start, each)));
                match prepared {
                    Ok(run_stats) => add(&mut counts.stats, run_stats),
                    Err(panic) => {
                        // The others stop waiting for this run.
                        progress.fail();
                        resume_unwind(panic)
                    }
                }
                binned[r].set(run).unwrap_or_else(|_| unreachable!("run {r} is binned once"));
                progress.binned();
            }
        }
        if !progress.wait() {
            // A thread's binning panicked: it hands the panic on.
            return counts;
        }
        let (runs, firsts, order) = lists.get_or_init(|| {
            let runs: Vec<&Run> = binned.iter().map(|r| *r.get().expect("every run is binned")).collect();
            let mut firsts = vec![0u32];
            firsts.extend(runs.iter().scan(0, |n, run| {
                *n += run.pieces.len() as u32;
                Some(*n)
            }));
            let pieces = |t: usize| runs.iter().map(|run| run.bins.get(t).map_or(0, Vec::len)).sum::<usize>();
            let mut order: Vec<usize> = (0..jobs.len()).collect();
            order.sort_by_key(|&t| std::cmp::Reverse(pieces(t)));
            (runs, firsts, order)
        });
        let shared = Shared {
            stages,
            paths: Paths::new(stages),
            mode: settings.interpolation,
            runs,
            firsts,
            width: size.0,
            start,
            shade,
        };
        while let Some(&t) = order.get(next_tile.fetch_add(1, Ordering::Relaxed)) {
            let job = &jobs[t];
            let (fragments, shaded, touched) = shared.tile(&mut job.lock().expect("a tile's lock"));
            counts.fragments += fragments;
            counts.shaded += shaded;
            counts.touched = union(counts.touched, touched);
        }
        counts
    };
    let counts = on_helpers(threads - 1, &work, |a, b| a.add(b));
    add(&mut stats, counts.stats);
    stats.fragments = counts.fragments;
    stats.shaded = counts.shaded;
    (stats, counts.touched)
}

/// How many of a draw's runs are binned, and whether a binning panicked: the threads wait for
/// all before they draw a tile.
struct Progress {
    count: usize,
    state: Mutex<(usize, bool)>,
    changed: Condvar,
}

impl Progress {
    /// `done` of `count` runs binned.
    fn new(count: usize, done: usize) -> Progress {
        Progress { count, state: Mutex::new((done, false)), changed: Condvar::new() }
    }

    fn binned(&self) {
        let mut state = self.state.lock().expect("the runs' progress");
        state.0 += 1;
        if state.0 == self.count {
            self.changed.notify_all();
        }
    }

    fn fail(&self) {
        self.state.lock().expect("the runs' progress").1 = true;
        self.changed.notify_all();
    }

    /// Waits until every run is binned: false if a binning panicked.
    fn wait(&self) -> bool {
        // The other threads are mostly a run's binning away: spinning a little spares the
        // wake-up of a thread put to sleep (tens of µs on a virtual machine).
        spin_until(|| {
            let state = self.state.lock().expect("the runs' progress");
            state.0 == self.count || state.1
        });
        let mut state = self.state.lock().expect("the runs' progress");
        while state.0 < self.count && !state.1 {
            state = self.changed.wait(state).expect("the runs' progress");
        }
        !state.1
    }
}

/// Runs `work` on the calling thread and on `helpers` threads at once and merges what each
/// returns with `merge`. The helpers are kept from one draw to the next (a pool per number of
/// helpers): starting a thread for every frame cost some 80 µs of a 2 ms Spot frame, its stack
/// faulted in page by page and handed back to the system when it ended. `work` must finish when
/// the calling thread alone runs it: a helper may start late, after another caller's work.
#[cfg(not(target_arch = "wasm32"))]
fn on_helpers<R: Send>(helpers: usize, work: &(impl Fn() -> R + Sync), merge: impl Fn(&mut R, R)) -> R {
    use std::sync::Arc;
    static POOLS: Mutex<Vec<(usize, Arc<rayon::ThreadPool>)>> = Mutex::new(Vec::new());
    let pool = {
        let mut pools = POOLS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        match pools.iter().find(|(n, _)| *n == helpers) {
            Some((_, pool)) => Some(Arc::clone(pool)),
            None => {
                let built = rayon::ThreadPoolBuilder::new()
                    .num_threads(helpers)
                    .thread_name(|i| format!("tutor-draw-{i}"))
                    .build();
                // Without threads to start, the calling thread does all the work.
                built.ok().map(|pool| {
                    let pool = Arc::new(pool);
                    pools.push((helpers, Arc::clone(&pool)));
                    pool
                })
            }
        }
    };
    let Some(pool) = pool else { return work() };
    // The helpers still lingering after the last draw stop spinning and take this one's work.
    let draw = DRAWS.fetch_add(1, Ordering::Relaxed).wrapping_add(1);
    let (results, finished) = (Mutex::new(Vec::with_capacity(helpers)), AtomicUsize::new(0));
    let mine = pool.in_place_scope(|s| {
        for _ in 0..helpers {
            s.spawn(|_| {
                let result = work();
                results.lock().expect("the helpers' results").push(result);
                finished.fetch_add(1, Ordering::Release);
            });
        }
        let mine = work();
        // The helpers end about when this thread does: waiting for them by spinning spares
        // this thread's wake-up. (A panic in a helper reaches the caller from the scope.)
        spin_until(|| finished.load(Ordering::Acquire) == helpers);
        mine
    });
    // A thread that waits for work sleeps within some 30 µs, and waking it costs this thread
    // and it tens of µs each: the helpers spin instead until the next draw starts (a frame
    // drawn after this one), for at most 200 µs.
    for _ in 0..helpers {
        pool.spawn(move || spin_until(|| DRAWS.load(Ordering::Relaxed) != draw));
    }
    let mut all = mine;
    for result in results.into_inner().expect("the helpers' results") {
        merge(&mut all, result);
    }
    all
}

/// The number of draws that have called on helpers, for the helpers lingering after one.
#[cfg(not(target_arch = "wasm32"))]
static DRAWS: AtomicUsize = AtomicUsize::new(0);

/// The browser build has no threads: the calling thread does all the work.
#[cfg(target_arch = "wasm32")]
fn on_helpers<R>(_helpers: usize, work: &impl Fn() -> R, _merge: impl Fn(&mut R, R)) -> R {
    work()
}

/// Spins until `done`, for at most about 200 µs.
fn spin_until(done: impl Fn() -> bool) {
    // (No clock in the browser build, which draws on one thread.)
    if cfg!(target_arch = "wasm32") {
        return;
    }
    let start = std::time::Instant::now();
    while start.elapsed() < std::time::Duration::from_micros(200) {
        for _ in 0..64 {
            if done() {
                return;
            }
            std::hint::spin_loop();
        }
    }
}

/// What one thread counted: its run's triangles, its tiles' fragments and shaded pixels, and
/// the pixels its tiles' pieces cover.
#[derive(Default)]
struct Counts {
    stats: DrawStats,
    fragments: usize,
    shaded: usize,
    touched: Option<PixelRect>,
}

impl Counts {
    fn add(&mut self, other: Counts) {
        add(&mut self.stats, other.stats);
        self.fragments += other.fragments;
        self.shaded += other.shaded;
        self.touched = union(self.touched, other.touched);
    }
}

/// The smallest rectangle holding both (either may be none).
fn union(a: Option<PixelRect>, b: Option<PixelRect>) -> Option<PixelRect> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.union(&b)),
        _ => a.or(b),
    }
}

/// One tile's rows of the framebuffer and the kept values; index `(y − y0) · width + x`.
struct Tile<'a, T, C> {
    /// The tile's number: its rows start at `index · TILE_ROWS`.
    index: usize,
    depth: &'a mut [f32],
    id: &'a mut [i32],
    color: &'a mut [C],
    kept: &'a mut [T],
}

/// What every tile reads: the stages, the binned runs and the shader.
struct Shared<'a, S: ?Sized, G> {
    stages: &'a S,
    paths: Paths,
    mode: Interpolation,
    /// The runs in triangle order.
    runs: &'a [&'a Run],
    /// The pieces before each run, over all runs in order, and after the last.
    firsts: &'a [u32],
    width: u32,
    start: Start,
    shade: &'a G,
}

impl<'a, S, G, T> Shared<'a, S, G>
where
    S: Stages + ?Sized,
    G: FragmentShader<Kept = T>,
{
    /// The run of piece `k` counted over all runs in order.
    #[inline]
    fn run_of(&self, k: usize) -> Option<usize> {
        // The last run that starts at or before k: an empty run starts where the next does.
        let r = self.firsts.partition_point(|&first| first as usize <= k).checked_sub(1)?;
        (r < self.runs.len()).then_some(r)
    }

    /// Both passes over one tile: its fragments, its shaded pixels and the pixels its pieces'
    /// bounding boxes cover (all it may have written but for the clear).
    fn tile<C: Colour>(&self, tile: &mut Tile<T, C>) -> (usize, usize, Option<PixelRect>) {
        let (stages, width) = (self.stages, self.width);
        let rows = (tile.depth.len() / width as usize) as u32;
        let y0 = tile.index as u32 * TILE_ROWS;
        let y1 = y0 + rows - 1;
        let cleared =
            match self.start {
                Start::AsItIs | Start::Clear(Drawn::Nothing) => None,
                Start::Clear(Drawn::Unknown) => Some(PixelRect { x0: 0, y0, x1: width - 1, y1 }),
                Start::Clear(Drawn::Inside(r)) => (r.y0 <= y1 && r.y1 >= y0 && r.x0 < width)
                    .then(|| PixelRect { y0: r.y0.max(y0), y1: r.y1.min(y1), x1: r.x1.min(width - 1), ..r }),
            };
        if let Some(r) = cleared {
            for y in r.y0..=r.y1 {
                let span = ((y - y0) * width + r.x0) as usize..((y - y0) * width + r.x1 + 1) as usize;
                tile.color[span.clone()].fill(C::CLEAR);
                // (2.6) the depth buffer starts at +∞.
                tile.depth[span.clone()].fill(f32::INFINITY);
                tile.id[span].fill(-1);
            }
        }
        let index = |x: u32, y: u32| ((y - y0) * width + x) as usize;
        let mut fragments = 0;
        let mut touched: Option<PixelRect> = None;
        // Pass 1: visibility, the tile's pieces in draw order: run by run, each in its order.
        for (run, &first) in self.runs.iter().zip(self.firsts) {
            for &k in &run.bins[tile.index] {
                let (piece, b) = (&run.pieces[k as usize], &run.boxes[k as usize]);
                let rect = PixelRect { y0: b.rect.y0.max(y0), y1: b.rect.y1.min(y1), ..b.rect };
                touched = Some(touched.map_or(rect, |t| t.union(&rect)));
                let coverage = if self.paths.fast_scan {
                    Coverage::Scan(piece.scan)
                } else {
                    Coverage::Stages(stages, run.piece_stages[k as usize].points)
                };
                let (z, won) = (Vec3::from(b.z), winning(first + k));
                if self.paths.fast_depth {
                    // Four pixels at a time, as the one-thread draw's pass 1: the same bits.
                    let mut pass = DepthPass {
                        depth: &mut *tile.depth,
                        ids: &mut *tile.id,
                        row0: y0,
                        width: width as usize,
                    };
                    fragments += pass.run(&piece.scan, rect, z, won);
                    continue;
                }
                coverage.for_each_covered(rect, |x, y, bary_screen| {
                    fragments += 1;
                    let i = index(x, y);
                    if depth_step(stages, bary_screen, z, &mut tile.depth[i]).passed {
                        tile.id[i] = won;
                    }
                });
            }
        }
        // Pass 2: shading, once per covered pixel of the tile.
        let Some(rect) = touched else { return (fragments, 0, None) };
        let mut shaded = 0;
        let mut waiting = Waiting::new();
        let mut store = |i: usize, (colour, value): (Vec3, T)| {
            tile.color[i] = C::store(colour);
            tile.kept[i] = value;
        };
        // The pieces of the run of the last piece shaded: its neighbours' are mostly there too.
        let (mut seen, mut seen_run) = (0..0, self.runs[0]);
        for y in rect.y0..rect.y1 + 1 {
            // The centre's x stepped by 1, exact as in the scan: no conversion per pixel.
            let mut centre = pixel_centre(rect.x0, y);
            for x in rect.x0..rect.x1 + 1 {
                let at = At { x, y, centre };
                centre.x += 1.0;
                let i = index(x, y);
                let Some(k) = winning_piece(tile.id[i]) else { continue };
                if !seen.contains(&k) {
                    let Some(r) = self.run_of(k) else { continue };
                    (seen, seen_run) = (self.firsts[r] as usize..self.firsts[r + 1] as usize, self.runs[r]);
                }
                let (run, k) = (seen_run, k - seen.start);
                let piece = &run.pieces[k];
                tile.id[i] = piece.triangle as i32;
                let own = self.paths.keep_stages.then(|| &run.piece_stages[k]);
                let fragment =
                    self.paths.fragment(stages, self.mode, piece, &run.noperspective, own, at, tile.depth[i]);
                shaded += 1;
                if G::FOUR_AT_ONCE {
                    waiting.push(i, fragment, |four| self.shade.shade4(four), &mut store);
                    continue;
                }
                store(i, self.shade.shade(&fragment));
            }
        }
        // The last one to three, one at a time. (Behind the constant, so that a shader of one
        // pixel at a time is called from one place in this function, where it is inlined.)
        if G::FOUR_AT_ONCE {
            waiting.finish(|fragment| self.shade.shade(fragment), &mut store);
        }
        (fragments, shaded, touched)
    }
}

#[cfg(test)]
mod tests;
