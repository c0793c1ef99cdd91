//! The draw: every triangle through `prepare`, coverage and the depth test, then the shader
//! once per covered pixel — with the stages of any [`Stages`].

use arrayvec::ArrayVec;
use glam::{Vec2, Vec3, Vec3A};

use super::clip::{prepare_each, ClipVertex, Cull, ScreenMapping, Skip};
use super::coverage::{pixel_centre, PixelRect, ScreenTriangle};
use super::cpu::with_avx2;
use super::scan::{DepthPass, Scan};
use crate::framebuffer::{Colour, Framebuffer};
use crate::stages::{Stage, Stages};
use crate::varyings::{perspective_weights, Interpolation, Varyings};

/// How [`draw`] treats triangles.
#[derive(Clone, Copy, Debug, Default)]
pub struct RasterSettings {
    /// Naive or perspective-correct.
    pub interpolation: Interpolation,
    /// Back-face culling.
    pub cull: Cull,
}

/// Counts of what happened to the triangles of one or more draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// Triangles submitted.
    pub triangles: usize,
    /// Triangles that were cut by a clip plane (near, far, the guard band, w > 0).
    pub clipped: usize,
    /// Skipped for NaN or infinite coordinates.
    pub non_finite: usize,
    /// Skipped as entirely behind the near plane.
    pub behind_near: usize,
    /// Skipped as entirely beyond the far plane.
    pub beyond_far: usize,
    /// Skipped as outside the view volume otherwise (far off to a side, w ≤ 0).
    pub outside: usize,
    /// Skipped for zero area.
    pub degenerate: usize,
    /// Dropped by back-face culling.
    pub culled: usize,
    /// Covered pixel centres (fragments) before the depth test.
    pub fragments: usize,
    /// Fragments that passed the depth test and were shaded.
    pub shaded: usize,
}

impl DrawStats {
    /// Triangles skipped for any reason.
    pub fn skipped(&self) -> usize {
        self.non_finite + self.behind_near + self.beyond_far + self.outside + self.degenerate + self.culled
    }

    /// Counts what [`prepare_each`] made of one triangle: clipped, or skipped and why.
    pub(crate) fn record(&mut self, prepared: Result<bool, Skip>) {
        match prepared {
            Ok(clipped) => self.clipped += clipped as usize,
            Err(skip) => self.count(skip),
        }
    }

    fn count(&mut self, skip: Skip) {
        match skip {
            Skip::NonFinite => self.non_finite += 1,
            Skip::BehindNear => self.behind_near += 1,
            Skip::BeyondFar => self.beyond_far += 1,
            Skip::Outside => self.outside += 1,
            Skip::Degenerate => self.degenerate += 1,
            Skip::Culled => self.culled += 1,
        }
    }
}

/// What the shader sees at one pixel.
#[derive(Clone, Copy, Debug)]
pub struct Fragment<'a> {
    /// Pixel column.
    pub x: u32,
    /// Pixel row counted from the bottom (screen y).
    pub y: u32,
    /// Interpolated NDC z (the depth that was tested).
    pub z_ndc: f32,
    /// Screen-space barycentrics (α, β, γ) at the pixel centre.
    pub bary_screen: Vec3,
    /// The weights that made `varyings` (perspective-corrected or not, by the mode).
    pub bary: Vec3,
    /// (3.3) View depth `Z = 1/(α/w0 + β/w1 + γ/w2)`.
    pub view_depth: f32,
    /// The interpolated attributes.
    pub varyings: Varyings,
    /// Index of the triangle in the draw.
    pub triangle: usize,
    /// The attributes at the three vertices (of the clipped piece), for perspective-correct
    /// interpolation.
    pub vertices: &'a [Varyings; 3],
    /// The same for screen-space interpolation: `vertices`, except at a vertex made by
    /// clipping (see [`super::Prepared::noperspective`]).
    pub vertices_noperspective: &'a [Varyings; 3],
    /// 1/w at the three vertices.
    pub inv_w: Vec3,
}

impl Fragment<'_> {
    /// The attributes interpolated with `mode`, whatever mode the draw used.
    pub fn interpolate(&self, mode: Interpolation) -> Varyings {
        let vertices = match mode {
            Interpolation::Naive => self.vertices_noperspective,
            Interpolation::PerspectiveCorrect => self.vertices,
        };
        Varyings::weighted(vertices, weights(self.bary_screen, self.inv_w, mode))
    }
}

/// The interpolation weights of `mode`: (3.1) the screen weights or (3.2) the corrected ones.
#[inline]
pub fn weights(bary_screen: Vec3, inv_w: Vec3, mode: Interpolation) -> Vec3 {
    match mode {
        Interpolation::Naive => bary_screen,
        Interpolation::PerspectiveCorrect => perspective_weights(bary_screen, inv_w).0,
    }
}

/// The coverage of one piece as a draw with `stages` decides it: the vectorized scan for the
/// reference's `inside` and `barycentric`, else those two methods at every pixel centre of the
/// bounding box.
pub(crate) enum Coverage<'s, S: ?Sized> {
    /// The reference's, vectorized.
    Scan(Scan),
    /// Anyone's, one centre at a time.
    Stages(&'s S, [Vec2; 3]),
}

impl<'s, S: Stages + ?Sized> Coverage<'s, S> {
    pub(crate) fn new(stages: &'s S, fast: bool, tri: &ScreenTriangle) -> Self {
        if fast {
            Coverage::Scan(Scan::new(tri))
        } else {
            Coverage::Stages(stages, tri.points())
        }
    }

    /// Whether `stages` lets the draw use the vectorized scan.
    pub(crate) fn fast(stages: &S) -> bool {
        let reference = stages.reference_stages();
        reference.contains(Stage::Inside) && reference.contains(Stage::Barycentric)
    }

    /// Calls `f(x, y, (α, β, γ))` for every covered pixel of `rect`, bottom row first.
    #[inline]
    pub(crate) fn for_each_covered(&self, rect: PixelRect, mut f: impl FnMut(u32, u32, Vec3)) {
        match self {
            Coverage::Scan(scan) => scan.for_each_covered(rect, f),
            Coverage::Stages(stages, tri) => {
                for y in rect.y0..=rect.y1 {
                    for x in rect.x0..=rect.x1 {
                        let p = pixel_centre(x, y);
                        if stages.inside(*tri, p) {
                            f(x, y, stages.barycentric(*tri, p));
                        }
                    }
                }
            }
        }
    }
}

/// The weights of `mode` with `stages`: the screen weights, or (3.2) the corrected ones —
/// computed here for the reference (with the view depth (3.3) on the way), else by
/// [`Stages::perspective_weights`].
#[inline]
pub(crate) fn stage_weights<S: Stages + ?Sized>(
    stages: &S,
    fast: bool,
    mode: Interpolation,
    bary_screen: Vec3,
    w: Vec3,
    inv_w: Vec3,
) -> (Vec3, f32) {
    // On a sliver a few pixels wide and thousands long, f32 edge functions may give a weight
    // over 1; times a 1/w near 1/W_MIN that would overflow to ∞ and the weights to NaN.
    // (Vec3A's min is one SSE instruction; Vec3's, lane by lane with NaN checks, gives the
    // same numbers here: the weights of a covered centre are never NaN.)
    let b = Vec3::from(Vec3A::from(bary_screen).min(Vec3A::ONE));
    let (mut corrected, mut view_depth) = perspective_weights(b, inv_w);
    // There, too, α/w0 + β/w1 + γ/w2 may underflow to 0: fall back to the screen weights.
    if !view_depth.is_finite() {
        let sum = b.x + b.y + b.z;
        corrected = if sum > 0.0 { b / sum } else { Vec3::splat(1.0 / 3.0) };
        view_depth = 1.0 / inv_w.max_element();
    }
    let bary = match mode {
        Interpolation::Naive => bary_screen,
        Interpolation::PerspectiveCorrect if fast => corrected,
        Interpolation::PerspectiveCorrect => stages.perspective_weights(bary_screen, w),
    };
    (bary, view_depth)
}

/// What pass 2 of the one-thread draw calls at a pixel: any `FnMut(&Fragment) -> Vec3`, one
/// fragment at a time, or a shader that shades four fragments at once
/// ([`PassShader::FOUR_AT_ONCE`]).
pub(crate) trait PassShader {
    /// Whether pass 2 hands [`PassShader::shade4`] four fragments at a time.
    const FOUR_AT_ONCE: bool;
    /// The colour of `fragment`.
    fn shade(&mut self, fragment: &Fragment) -> Vec3;
    /// [`PassShader::shade`] of four fragments, to the bit.
    fn shade4(&mut self, fragments: &[Fragment; 4]) -> [Vec3; 4];
}

impl<F: FnMut(&Fragment) -> Vec3> PassShader for F {
    const FOUR_AT_ONCE: bool = false;
    #[inline(always)]
    fn shade(&mut self, fragment: &Fragment) -> Vec3 {
        self(fragment)
    }
    #[inline(always)]
    fn shade4(&mut self, fragments: &[Fragment; 4]) -> [Vec3; 4] {
        [self(&fragments[0]), self(&fragments[1]), self(&fragments[2]), self(&fragments[3])]
    }
}

/// Fragments waiting to be shaded four at a time, and the index of each one's pixel.
pub(crate) struct Waiting<'p> {
    fragments: ArrayVec<Fragment<'p>, 4>,
    at: [usize; 4],
}

impl<'p> Waiting<'p> {
    #[inline(always)]
    pub(crate) fn new() -> Waiting<'p> {
        Waiting { fragments: ArrayVec::new(), at: [0; 4] }
    }

    /// Adds `fragment`, at pixel `i`; with four waiting, shades them with `shade4` and hands
    /// each result to `store` with its pixel.
    #[inline(always)]
    pub(crate) fn push<K>(
        &mut self,
        i: usize,
        fragment: Fragment<'p>,
        shade4: impl FnOnce(&[Fragment<'p>; 4]) -> [K; 4],
        mut store: impl FnMut(usize, K),
    ) {
        self.at[self.fragments.len()] = i;
        self.fragments.push(fragment);
        if self.fragments.is_full() {
            let four = self.fragments.take().into_inner().unwrap_or_else(|_| unreachable!("four fragments"));
            for (i, result) in self.at.into_iter().zip(shade4(&four)) {
                store(i, result);
            }
        }
    }

    /// The last one to three, each shaded with `shade` and handed to `store`.
    #[inline(always)]
    pub(crate) fn finish<K>(
        self,
        mut shade: impl FnMut(&Fragment<'p>) -> K,
        mut store: impl FnMut(usize, K),
    ) {
        for (&i, fragment) in self.at.iter().zip(&self.fragments) {
            store(i, shade(fragment));
        }
    }
}

/// What pass 2 of [`draw_with`] reads: the stages, their paths and the kept pieces.
struct ShadePass<'p, S: ?Sized> {
    stages: &'p S,
    paths: Paths,
    pieces: &'p [Piece],
    piece_stages: &'p [PieceStages],
    noperspective: &'p [[Varyings; 3]],
}

/// The buffers of pass 2, as local slices: a store to a pixel then makes the loop reload no
/// buffer's address.
struct Pixels<'f, C> {
    color: &'f mut [C],
    depth: &'f [f32],
    id: &'f mut [i32],
    width: u32,
}

impl<S: Stages + ?Sized> ShadePass<'_, S> {
    /// Shades each pixel of `rect` that a piece won, once, in the order of a scan of the whole
    /// image, giving its id the piece's triangle: the number shaded.
    #[inline(always)]
    fn run<C: Colour, P: PassShader>(
        &self,
        mode: Interpolation,
        rect: PixelRect,
        pixels: Pixels<C>,
        shade: &mut P,
    ) -> usize {
        let Pixels { color, depth, id, width } = pixels;
        let mut shaded = 0;
        let mut waiting = Waiting::new();
        let mut store = |i: usize, colour: Vec3| color[i] = C::store(colour);
        // Half-open ranges: an inclusive one carries an end flag through every step.
        for y in rect.y0..rect.y1 + 1 {
            let row = y as usize * width as usize;
            // The centre's x stepped by 1, exact as in the scan: no conversion per pixel.
            let mut centre = pixel_centre(rect.x0, y);
            for x in rect.x0..rect.x1 + 1 {
                let at = At { x, y, centre };
                centre.x += 1.0;
                let i = row + x as usize;
                let Some(k) = winning_piece(id[i]) else { continue };
                let Some(piece) = self.pieces.get(k) else { continue };
                id[i] = piece.triangle as i32;
                let own = if self.paths.keep_stages { Some(&self.piece_stages[k]) } else { None };
                let fragment =
                    self.paths.fragment(self.stages, mode, piece, self.noperspective, own, at, depth[i]);
                shaded += 1;
                if P::FOUR_AT_ONCE {
                    waiting.push(i, fragment, |four| shade.shade4(four), &mut store);
                    continue;
                }
                store(i, shade.shade(&fragment));
            }
        }
        // (Behind the constant, so that a shader of one fragment is called from one place,
        // where it is inlined.)
        if P::FOUR_AT_ONCE {
            waiting.finish(|fragment| shade.shade(fragment), &mut store);
        }
        shaded
    }
}

/// What the depth test made of one fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthStep {
    /// The fragment's NDC depth (3.4).
    pub z_ndc: f32,
    /// The depth stored at the pixel before it (+∞ when none).
    pub stored: f32,
    /// Whether it replaced the stored fragment.
    pub passed: bool,
}

/// The depth test of one fragment with screen weights `bary_screen` of a piece whose vertices
/// have NDC depths `z`: its depth, and on a pass it becomes the `stored` one.
#[inline(always)]
pub(crate) fn depth_step<S: Stages + ?Sized>(
    stages: &S,
    bary_screen: Vec3,
    z: Vec3,
    stored: &mut f32,
) -> DepthStep {
    // (3.4) NDC z is affine in screen space: screen weights interpolate it exactly.
    // Clipping keeps the corners in [−1, 1]; rounding may step past it on a sliver, and
    // OpenGL clamps depth to the range.
    let z_ndc = bary_screen.dot(z).clamp(-1.0, 1.0);
    let before = *stored;
    // (2.7) compare with the stored depth, and on a pass replace it.
    let passed = stages.depth_test(z_ndc, before);
    if passed {
        *stored = z_ndc;
    }
    DepthStep { z_ndc, stored: before, passed }
}

/// Which of the vectorized paths a draw with some stages may take.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Paths {
    /// The scan for coverage and barycentrics ([`Coverage::fast`]).
    pub(crate) fast_scan: bool,
    /// The corrected weights computed here, not by [`Stages::perspective_weights`].
    pub(crate) fast_weights: bool,
    /// Whether pass 2 needs a piece's points and w ([`PieceStages`]).
    pub(crate) keep_stages: bool,
    /// Pass 1 four pixels at a time ([`DepthPass`]): the scan and the reference's depth test.
    pub(crate) fast_depth: bool,
}

impl Paths {
    #[inline]
    pub(crate) fn new<S: Stages + ?Sized>(stages: &S) -> Paths {
        let fast_scan = Coverage::fast(stages);
        let fast_weights = stages.reference_stages().contains(Stage::PerspectiveWeights);
        let fast_depth = fast_scan && stages.reference_stages().contains(Stage::DepthTest);
        Paths { fast_scan, fast_weights, keep_stages: !(fast_scan && fast_weights), fast_depth }
    }

    /// Pass 2 at pixel `(x, y)` of the piece that won it, whose depth is `z_ndc`: the
    /// barycentrics again (the same bits pass 1 saw), the weights of `mode` and the
    /// interpolated attributes. `own` is the piece's points and w when `keep_stages`;
    /// `noperspective` holds the screen-space attributes of the pieces that have them.
    #[inline(always)]
    pub(crate) fn fragment<'p, S: Stages + ?Sized>(
        self,
        stages: &S,
        mode: Interpolation,
        piece: &'p Piece,
        noperspective: &'p [[Varyings; 3]],
        own: Option<&PieceStages>,
        at: At,
        z_ndc: f32,
    ) -> Fragment<'p> {
        let At { x, y, centre } = at;
        let (bary_screen, w) = match own {
            Some(own) => {
                let bary_screen = if self.fast_scan {
                    piece.scan.barycentric_at_centre(centre)
                } else {
                    stages.barycentric(own.points, centre)
                };
                (bary_screen, own.w)
            }
            // The same bits as pass 1 computed for this pixel.
            None => (piece.scan.barycentric_at_centre(centre), Vec3::ZERO),
        };
        let (bary, view_depth) = stage_weights(stages, self.fast_weights, mode, bary_screen, w, piece.inv_w);
        let vertices_noperspective =
            noperspective.get(piece.noperspective as usize).unwrap_or(&piece.varyings);
        let own_vertices = match mode {
            Interpolation::Naive => vertices_noperspective,
            Interpolation::PerspectiveCorrect => &piece.varyings,
        };
        Fragment {
            x,
            y,
            z_ndc,
            bary_screen,
            bary,
            view_depth,
            varyings: Varyings::weighted(own_vertices, bary),
            triangle: piece.triangle,
            vertices: &piece.varyings,
            vertices_noperspective,
            inv_w: piece.inv_w,
        }
    }
}

/// A pixel and its centre, as floats.
#[derive(Clone, Copy, Debug)]
pub(crate) struct At {
    pub(crate) x: u32,
    pub(crate) y: u32,
    pub(crate) centre: Vec2,
}

impl At {
    #[inline]
    pub(crate) fn new(x: u32, y: u32) -> At {
        At { x, y, centre: pixel_centre(x, y) }
    }
}

/// What pass 2 of [`draw`] keeps of a piece: its scan setup, to recompute a pixel's
/// barycentrics to the same bits, its 1/w and attributes, its triangle's index and, for a piece
/// with a vertex made by clipping, where its screen-space attributes are kept.
pub(crate) struct Piece {
    pub(crate) scan: Scan,
    pub(crate) inv_w: Vec3,
    pub(crate) varyings: [Varyings; 3],
    pub(crate) triangle: usize,
    /// Index into the draw's screen-space attributes, or [`SAME`] when they are `varyings`.
    pub(crate) noperspective: u32,
}

/// [`Piece::noperspective`] of a piece whose attributes are the same for both interpolations.
pub(crate) const SAME: u32 = u32::MAX;

/// Keeps `piece`'s screen-space attributes in `store` when it has its own: their index, or
/// [`SAME`].
#[inline]
pub(crate) fn keep_noperspective(store: &mut Vec<[Varyings; 3]>, piece: &super::Prepared) -> u32 {
    match &piece.noperspective {
        None => SAME,
        Some(v) => {
            store.push(*v);
            store.len() as u32 - 1
        }
    }
}

/// Keeps what pass 2 needs of `piece` (triangle `id`, its coverage set up as `scan`): its
/// [`Piece`], its screen-space attributes when it has its own, and its [`PieceStages`] when
/// `keep_stages`.
#[inline]
pub(crate) fn keep_piece(
    pieces: &mut Vec<Piece>,
    piece_stages: &mut Vec<PieceStages>,
    noperspective: &mut Vec<[Varyings; 3]>,
    piece: &super::Prepared,
    scan: Scan,
    id: usize,
    keep_stages: bool,
) {
    let own_noperspective = keep_noperspective(noperspective, piece);
    pieces.push(Piece {
        scan,
        inv_w: piece.inv_w,
        varyings: piece.varyings,
        triangle: id,
        noperspective: own_noperspective,
    });
    if keep_stages {
        piece_stages.push(PieceStages { points: piece.screen.points(), w: piece.w });
    }
}

/// What pass 2 needs of a piece besides [`Piece`] when the stages are not all the reference's:
/// its screen points (for their `barycentric`) and clip w (for their `perspective_weights`).
pub(crate) struct PieceStages {
    pub(crate) points: [Vec2; 3],
    pub(crate) w: Vec3,
}

/// The memory [`draw_with`] needs besides the framebuffer, kept from one draw to the next so
/// that drawing frame after frame allocates nothing. It grows with the triangles, not the
/// pixels: the piece that wins a pixel is kept in the framebuffer's id buffer during the draw
/// (coded below −1, so that it is never a triangle's id).
#[derive(Default)]
pub struct DrawScratch {
    /// The pieces of the current draw.
    pub(crate) pieces: Vec<Piece>,
    /// Their points and w, for stages that are not the reference's.
    pub(crate) piece_stages: Vec<PieceStages>,
    /// The screen-space attributes of the pieces with a vertex made by clipping.
    pub(crate) noperspective: Vec<[Varyings; 3]>,
    /// The tiled draw's: each piece's bounding box and NDC depths, and each tile's pieces.
    pub(crate) tiles: super::tiles::TileScratch,
    /// The pixels the last draw with this scratch may have written: [`Drawn::Unknown`] until a
    /// draw says, so that a frame drawn into the same framebuffer clears only those.
    pub(crate) drawn: Drawn,
}

/// Where the last draw wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum Drawn {
    /// Not known (no draw yet, or one that does not tell): anywhere.
    #[default]
    Unknown,
    /// Nowhere: every triangle was off screen or skipped.
    Nothing,
    /// Only inside this rectangle (the union of the pieces' bounding boxes).
    Inside(PixelRect),
}

impl Drawn {
    /// The pixels `touched`, the union of the bounding boxes of a draw's pieces.
    pub(crate) fn from(touched: Option<PixelRect>) -> Drawn {
        touched.map_or(Drawn::Nothing, Drawn::Inside)
    }
}

impl DrawScratch {
    /// Says that the framebuffer this scratch draws into next is blank (new): nothing to clear.
    pub(crate) fn frame_is_blank(&mut self) {
        self.drawn = Drawn::Nothing;
    }

    /// Clears what the last draw with this scratch wrote into `fb` — everything when that is
    /// not known — to what [`Framebuffer::blank`] makes. `fb` must be the framebuffer that draw
    /// drew into, unchanged since but for the draw: on a frame of Spot, a quarter of the pixels
    /// are cleared instead of all of them.
    pub(crate) fn clear_drawn<C: Colour>(&mut self, fb: &mut Framebuffer<C>) {
        match std::mem::take(&mut self.drawn) {
            Drawn::Unknown => fb.clear(),
            Drawn::Nothing => {}
            Drawn::Inside(rect) => fb.clear_rect(rect),
        }
    }
}

impl DrawScratch {
    /// The bytes its buffers hold (their capacity): some 200 bytes a drawn piece, none a pixel.
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.pieces.capacity() * size_of::<Piece>()
            + self.piece_stages.capacity() * size_of::<PieceStages>()
            + self.noperspective.capacity() * size_of::<[Varyings; 3]>()
            + self.tiles.heap_bytes()
    }
}

/// The id that pass 1 leaves at a pixel that piece `k` is winning: below −1, so never a
/// triangle's id (0 or more) nor "none" (−1). Pass 2 reads the piece back with
/// [`winning_piece`] and writes the triangle's id: the draw needs no per-pixel buffer of its own
/// (4 bytes a pixel, 133 MB at 7680×4320).
#[inline(always)]
pub(crate) fn winning(k: u32) -> i32 {
    debug_assert!(k < i32::MAX as u32 - 1, "piece {k} has no id below −1");
    -2 - k as i32
}

/// The piece that [`winning`] left at a pixel whose id is `id`; `None` for a triangle's id or −1.
#[inline(always)]
pub(crate) fn winning_piece(id: i32) -> Option<usize> {
    (id < -1).then(|| (-2 - id) as usize)
}

/// Draws triangles into `fb` with the stages of `stages`: coverage, the depth test (with the
/// reference, the smaller NDC z wins and ties keep the earlier triangle), then `shade` once for
/// each pixel's visible fragment. Triangle ids are their index in `triangles`. Non-finite,
/// degenerate and fully clipped triangles are skipped and counted.
///
/// It runs in two passes. Pass 1, visibility: every triangle's covered pixels go through the
/// depth test, and each pixel remembers the triangle piece that won it (in its id, coded below
/// −1 until pass 2 writes the triangle's id there). Pass 2, shading: each covered pixel is
/// shaded once, with its winner's attributes. The image is the same as
/// shading every fragment that passes the depth test as it arrives, but a pixel that several
/// triangles cover is shaded once, not once per triangle.
pub fn draw<S, I, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    triangles: I,
    settings: &RasterSettings,
    shade: impl FnMut(&Fragment) -> Vec3,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    C: Colour,
{
    draw_with(stages, fb, &mut DrawScratch::default(), triangles, settings, shade)
}

/// [`draw`], reusing `scratch`'s memory for the pieces.
pub fn draw_with<S, I, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    shade: impl FnMut(&Fragment) -> Vec3,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    C: Colour,
{
    draw_with_shader(stages, fb, scratch, triangles, settings, shade)
}

/// [`draw_with`] with a shader that may shade four fragments at once.
pub(crate) fn draw_with_shader<S, I, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    shade: impl PassShader,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    C: Colour,
{
    with_avx2(
        #[inline(always)]
        move || draw_body(stages, fb, scratch, triangles, settings, shade),
    )
}

/// [`draw_with`]'s two passes.
#[inline(always)]
fn draw_body<S, I, C>(
    stages: &S,
    fb: &mut Framebuffer<C>,
    scratch: &mut DrawScratch,
    triangles: I,
    settings: &RasterSettings,
    mut shade: impl PassShader,
) -> DrawStats
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
    C: Colour,
{
    let mut stats = DrawStats::default();
    let (width, height) = (fb.width, fb.height);
    let map = ScreenMapping::new(stages, width, height);
    let paths = Paths::new(stages);
    let (fast_scan, keep_stages, fast_depth) = (paths.fast_scan, paths.keep_stages, paths.fast_depth);
    let DrawScratch { pieces, piece_stages, noperspective, drawn, .. } = scratch;
    // Until this draw is done, it may have written anywhere.
    *drawn = Drawn::Unknown;
    let triangles = triangles.into_iter();
    pieces.clear();
    piece_stages.clear();
    noperspective.clear();
    // Room for a piece per triangle up front, instead of growing (and copying) as they come.
    pieces.reserve(triangles.size_hint().0);
    // The pixels pass 1 can touch: the union of the pieces' bounding boxes.
    let mut touched: Option<PixelRect> = None;
    // Pass 1: visibility. (The id is counted by hand: `enumerate` would copy each triangle.)
    for tri in triangles {
        let id = stats.triangles;
        stats.triangles += 1;
        let prepared = prepare_each(&tri, &map, settings.cull, |piece| {
            let Some(rect) = piece.screen.bounding_box(width, height) else { return };
            touched = Some(touched.map_or(rect, |t| t.union(&rect)));
            let k = pieces.len() as u32;
            let z = Vec3::new(piece.screen.v[0].z, piece.screen.v[1].z, piece.screen.v[2].z);
            let coverage = Coverage::new(stages, fast_scan, &piece.screen);
            // The buffers as local slices and the count as a local: held in registers through
            // the loop, where fields behind the closure's captures are reloaded after every store.
            let (depth, ids) = (&mut fb.depth[..], &mut fb.id[..]);
            let (width, won) = (width as usize, winning(k));
            let fragments = match &coverage {
                Coverage::Scan(scan) if fast_depth => {
                    DepthPass { depth, ids, row0: 0, width }.run(scan, rect, z, won)
                }
                _ => {
                    let mut fragments = 0;
                    coverage.for_each_covered(rect, |x, y, bary_screen| {
                        fragments += 1;
                        let i = y as usize * width + x as usize;
                        if depth_step(stages, bary_screen, z, &mut depth[i]).passed {
                            ids[i] = won;
                        }
                    });
                    fragments
                }
            };
            stats.fragments += fragments;
            // A piece that covers no pixel centre is never shaded: pass 2 need not keep it
            // (most of the triangles of a dense mesh are smaller than a pixel).
            if fragments == 0 {
                return;
            }
            let scan = match coverage {
                Coverage::Scan(scan) => scan,
                Coverage::Stages(..) => Scan::new(&piece.screen),
            };
            keep_piece(pieces, piece_stages, noperspective, piece, scan, id, keep_stages);
        });
        match prepared {
            Ok(clipped) => stats.clipped += clipped as usize,
            Err(skip) => stats.count(skip),
        }
    }
    *drawn = Drawn::from(touched);
    // Pass 2: shading, once per covered pixel, in the same order as a scan of the whole image.
    let Some(rect) = touched else { return stats };
    let pass = ShadePass {
        stages,
        paths,
        pieces: &pieces[..],
        piece_stages: &piece_stages[..],
        noperspective: &noperspective[..],
    };
    let pixels = Pixels { color: &mut fb.color[..], depth: &fb.depth[..], id: &mut fb.id[..], width };
    let shaded = pass.run(settings.interpolation, rect, pixels, &mut shade);
    stats.shaded = shaded;
    stats
}
