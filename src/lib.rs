//! tutor: the software rasterization pipeline, taught stage by stage on one shared rasterizer.
//!
//! `src/` holds the rasterizer, split by pipeline stage; `lessons/` holds one module per
//! lesson, listed in order by [`lessons::all`].

#![warn(missing_docs)]

pub mod budget;
pub mod cli;
pub mod antialias;
pub mod compare;
pub mod delegate;
pub mod diff_cmd;
pub mod error;
pub mod figure;
pub mod framebuffer;
pub mod fuzz_checks;
pub mod games101;
pub mod learn_cmd;
pub mod learner;
pub mod lesson;
pub mod mesh;
pub mod mipmap;
pub mod npy;
pub mod output_set;
pub mod overlay;
pub mod pipeline;
pub mod practice;
pub mod raster;
pub mod raster_cmd;
pub mod render_cmd;
pub mod report;
pub mod runner;
pub mod scene_file;
pub mod shading;
pub mod stages;
pub mod subdivide;
pub mod tangent;
pub mod text;
pub mod texture;
pub mod trace;
pub mod trace_cmd;
pub mod transform;
pub mod varyings;
pub mod viewport;
pub mod watch;

#[path = "../lessons/mod.rs"]
pub mod lessons;

pub use error::{Result, TutorError};
pub use framebuffer::Framebuffer;
pub use lesson::{Checkpoint, Lesson, LessonRun, Outcome, RunContext};
pub use mesh::Mesh;
pub use raster::{
    draw, draw_capture, draw_with, ClipVertex, Cull, DrawScratch, DrawStats, Fragment, PixelMap,
    RasterSettings, ScreenTriangle,
};
pub use stages::{Reference, Stage, StageSet, Stages};
pub use texture::{Filter, Texture};
pub use varyings::{Interpolation, Varyings};
pub use viewport::{image_row, image_row_of_pixel, screen_from_ndc, viewport};
