//! The draw at one pixel, step by step: what [`super::draw`] does there, through the same code
//! (its clipping and viewport, its coverage, its depth test, its pass 2), kept instead of
//! thrown away, so that `tutor trace` can show it and shade exactly the fragment the draw
//! shades.

use glam::Vec3;

use super::clip::{prepare_each, ClipVertex, Prepared, ScreenMapping};
use super::coverage::PixelRect;
use super::draw::{
    depth_step, keep_noperspective, At, Coverage, DepthStep, Fragment, Paths, Piece, PieceStages,
    RasterSettings,
};
use super::scan::Scan;
use crate::stages::Stages;

/// A triangle piece whose bounding box holds the pixel, and what the draw made of it there.
#[derive(Clone, Copy, Debug)]
pub struct Candidate {
    /// The triangle's index in the draw.
    pub triangle: usize,
    /// The triangle as submitted, in clip space.
    pub clip: [ClipVertex; 3],
    /// Whether the near plane cut the triangle (this is one of its pieces).
    pub clipped: bool,
    /// The piece on screen.
    pub piece: Prepared,
    /// (2.5) Its bounding box, clamped to the image.
    pub rect: PixelRect,
    /// (2.2) The barycentrics the draw's coverage handed out at the pixel; `None`: not covered.
    pub covered: Option<Vec3>,
    /// The depth test, for a covered pixel.
    pub depth: Option<DepthStep>,
}

/// One pixel of a draw: every candidate in draw order, and the winner.
pub struct PixelProbe {
    /// Pixel column.
    pub x: u32,
    /// Pixel row counted from the bottom (screen y).
    pub y: u32,
    /// The pieces whose bounding box holds the pixel, in the order the draw meets them.
    pub candidates: Vec<Candidate>,
    /// The index in `candidates` of the one that won the depth test last.
    pub winner: Option<usize>,
    /// The depth stored at the pixel when the draw is done (+∞ when none).
    pub stored_depth: f32,
    paths: Paths,
    settings: RasterSettings,
    pieces: Vec<Piece>,
    piece_stages: Vec<PieceStages>,
    noperspective: Vec<[crate::varyings::Varyings; 3]>,
}

/// Runs pass 1 of [`super::draw`] for pixel `(x, y)` (y counted from the bottom) of a
/// `width`×`height` image: every triangle through the draw's clipping and viewport, the
/// pieces whose clamped bounding box holds the pixel through its coverage and depth test,
/// in the same order.
pub fn probe<S, I>(
    stages: &S,
    (width, height): (u32, u32),
    triangles: I,
    settings: &RasterSettings,
    (x, y): (u32, u32),
) -> PixelProbe
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    let map = ScreenMapping::new(stages, width, height);
    let paths = Paths::new(stages);
    let pixel = PixelRect { x0: x, y0: y, x1: x, y1: y };
    let mut probe = PixelProbe {
        x,
        y,
        candidates: Vec::new(),
        winner: None,
        stored_depth: f32::INFINITY,
        paths,
        settings: *settings,
        pieces: Vec::new(),
        piece_stages: Vec::new(),
        noperspective: Vec::new(),
    };
    for (id, tri) in triangles.into_iter().enumerate() {
        let mut pieces = Vec::new();
        let clipped = prepare_each(&tri, &map, settings.cull, |piece| pieces.push(*piece));
        let Ok(clipped) = clipped else { continue };
        for piece in pieces {
            let Some(rect) = piece.screen.bounding_box(width, height) else { continue };
            if !rect.contains(x, y) {
                continue;
            }
            let z = Vec3::new(piece.screen.v[0].z, piece.screen.v[1].z, piece.screen.v[2].z);
            let mut covered = None;
            Coverage::new(stages, paths.fast_scan, &piece.screen).for_each_covered(pixel, |_, _, b| {
                covered = Some(b);
            });
            let depth = covered.map(|b| depth_step(stages, b, z, &mut probe.stored_depth));
            if depth.is_some_and(|d| d.passed) {
                probe.winner = Some(probe.candidates.len());
            }
            let noperspective = keep_noperspective(&mut probe.noperspective, &piece);
            probe.pieces.push(Piece {
                scan: Scan::new(&piece.screen),
                inv_w: piece.inv_w,
                varyings: piece.varyings,
                triangle: id,
                noperspective,
            });
            probe.piece_stages.push(PieceStages { points: piece.screen.points(), w: piece.w });
            probe.candidates.push(Candidate {
                triangle: id,
                clip: tri,
                clipped,
                piece,
                rect,
                covered,
                depth,
            });
        }
    }
    probe
}

impl PixelProbe {
    /// The winner's candidate, if any.
    pub fn winner(&self) -> Option<&Candidate> {
        self.winner.map(|k| &self.candidates[k])
    }

    /// Calls `f` with the fragment pass 2 of the draw shades at the pixel — the same
    /// barycentrics, weights and attributes — or returns `None` when nothing covers it.
    pub fn with_fragment<S: Stages + ?Sized, R>(
        &self,
        stages: &S,
        f: impl FnOnce(&Fragment) -> R,
    ) -> Option<R> {
        let k = self.winner?;
        let own = self.paths.keep_stages.then(|| &self.piece_stages[k]);
        let mode = self.settings.interpolation;
        let fragment = self.paths.fragment(
            stages,
            mode,
            &self.pieces[k],
            &self.noperspective,
            own,
            At::new(self.x, self.y),
            self.stored_depth,
        );
        Some(f(&fragment))
    }
}
