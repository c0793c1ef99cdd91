//! Triangles: homogeneous clipping in clip space (near, far, w > 0 and a guard band), the perspective divide and the viewport
//! (`clip.rs`); edge functions at pixel centres, the top-left rule and the bounding box as
//! lesson 2 writes them (`coverage.rs`) and the same test vectorized, a row at a time
//! (`scan.rs`); the depth test and the shader (`draw.rs`); the same draw at one pixel, kept
//! step by step for `tutor trace` (`probe.rs`).
//!
//! The pipeline of one triangle is [`prepare`] (clip, divide, viewport, set up edges), then
//! the bounding-box scan, then the depth test and the shader in [`draw`], all with the stages
//! of a [`crate::stages::Stages`]; [`draw_capture`] keeps a value per shaded pixel besides the
//! colour, in a [`PixelMap`] (`capture.rs`).

mod capture;
mod clip;
pub(crate) mod coverage;
mod cpu;
mod draw;
mod probe;
mod scan;
mod tiles;

pub use capture::{draw_capture, PixelMap};
pub use clip::{
    clipped_polygon, prepare, prepare_mapped, ClipVertex, Cull, Pieces, Prepared, ScreenMapping, Skip,
    GUARD_BAND, W_MIN,
};
pub use coverage::{pixel_centre, PixelRect, ScreenTriangle};
pub use draw::{draw, draw_with, weights, DepthStep, DrawScratch, DrawStats, Fragment, RasterSettings};
pub(crate) use draw::{draw_with_shader, PassShader};
pub use probe::{probe, Candidate, PixelProbe};
pub(crate) use tiles::redraw_threads;
pub use tiles::{
    clear_and_draw_threads, default_threads, draw_threads, draw_threads_keeping, ByIndex, FragmentShader,
    TILE_ROWS,
};
