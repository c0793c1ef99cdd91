//! tutor: the software rasterization pipeline, taught stage by stage on one shared rasterizer.
//!
//! `src/` holds the rasterizer, split by pipeline stage; `lessons/` holds one module per
//! lesson, listed in order by `lessons::all`.
//!
//! Without the default feature `native` the crate is the core alone — the rasterizer, the
//! GAMES101 shaders, the trace and the tutor's own assets embedded — with no file system and
//! no threads, so it builds for `wasm32-unknown-unknown` (`web/`, `cargo xtask web`).

#![warn(missing_docs)]

pub mod antialias;
pub mod assets;
pub mod budget;
#[cfg(feature = "native")]
pub mod cli;
pub mod compare;
#[cfg(feature = "native")]
pub mod delegate;
pub mod dense;
#[cfg(feature = "native")]
pub mod diff_cmd;
pub mod error;
#[cfg(feature = "native")]
pub mod figure;
pub mod framebuffer;
#[cfg(feature = "native")]
pub mod fuzz_checks;
pub mod games101;
pub mod i18n;
pub mod lanes;
#[cfg(feature = "native")]
pub mod learn_cmd;
#[cfg(feature = "native")]
pub mod learner;
#[cfg(feature = "native")]
pub mod lesson;
pub mod mesh;
#[cfg(feature = "native")]
mod mesh_stream;
pub mod mipmap;
#[cfg(feature = "native")]
pub mod npy;
#[cfg(feature = "native")]
pub mod output_set;
#[cfg(feature = "native")]
pub mod overlay;
pub mod pipeline;
#[cfg(feature = "native")]
pub mod placement;
#[cfg(feature = "native")]
pub mod practice;
pub mod raster;
#[cfg(feature = "native")]
pub mod raster_cmd;
#[cfg(feature = "native")]
pub mod render_cmd;
#[cfg(feature = "native")]
pub mod report;
#[cfg(feature = "native")]
pub mod runner;
#[cfg(feature = "native")]
pub mod scene_file;
pub mod shading;
pub mod stages;
pub mod subdivide;
pub mod tangent;
#[cfg(feature = "native")]
pub mod text;
pub mod texture;
pub mod trace;
#[cfg(feature = "native")]
pub mod trace_cmd;
pub mod transform;
pub mod varyings;
pub mod viewport;
#[cfg(feature = "native")]
pub mod watch;

#[cfg(feature = "native")]
#[path = "../lessons/mod.rs"]
pub mod lessons;

pub use error::{Result, TutorError};
pub use framebuffer::Framebuffer;
#[cfg(feature = "native")]
pub use lesson::{Checkpoint, Lesson, LessonRun, Outcome, RunContext};
pub use mesh::Mesh;
pub use raster::{
    default_threads, draw, draw_capture, draw_threads, draw_with, ClipVertex, Cull, DrawScratch, DrawStats,
    Fragment, PixelMap, RasterSettings, ScreenTriangle,
};
pub use stages::{Reference, Stage, StageSet, Stages};
pub use texture::{Filter, Texture};
pub use varyings::{Interpolation, Varyings};
pub use viewport::{image_row, image_row_of_pixel, screen_from_ndc, viewport};
