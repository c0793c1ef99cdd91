//! One pixel's story: every stage of the GAMES101 frame at one pixel, in order, with its
//! formula tag and its numbers — the candidates' vertex stage, their coverage, the depth tests,
//! the winner's weights and attributes, the texels read, the tangent frame, the lights, and the
//! colour `tutor render` writes there.
//!
//! It does not compute the pixel a second way. The coverage, the depth tests and the fragment
//! come from [`crate::raster::probe`], which runs the draw's own code at the pixel, and the
//! colour from [`crate::games101::shade`], the one shader the render calls, here with a
//! recorder that keeps what it is told. So the colour is the rendered pixel by construction.
//!
//! ```
//! use tutor::games101::{render, Frame, Inputs, Shader};
//! use tutor::{Interpolation, Mesh, Reference};
//!
//! let mesh = Mesh::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/sphere.obj").as_ref()).unwrap();
//! let inputs = Inputs { mesh: &mesh, texture: None, height_map: None };
//! let frame = Frame { width: 80, height: 60, interpolation: Interpolation::PerspectiveCorrect, ..Frame::default() };
//! let t = tutor::trace::trace(&Reference, Shader::Phong, inputs, &frame, (40, 30)).unwrap();
//! assert!(t.covered);
//! // The colour is the pixel the render writes.
//! let img = render(Shader::Phong, inputs, &frame).unwrap().framebuffer.to_image();
//! assert_eq!(t.colour, img.get_pixel(40, 30).0);
//! assert!(tutor::trace::text(&t).contains("perspective weights (3.2)"));
//! ```

#[cfg(feature = "native")]
mod closeup;
mod compare;
mod record;
mod report;

use glam::{Mat4, Vec2, Vec3};

#[cfg(feature = "native")]
pub use closeup::closeup;
pub use compare::{first_difference, Difference};
pub use report::{json, text};

use crate::error::{Result, TutorError};
use crate::framebuffer::{to_rgb8, CLEAR_COLOUR};
use crate::games101::{matrices_with, setup, shade, Frame, Inputs, Setup, Shader, BAD_NORMAL};
use crate::raster::{probe, Candidate, ScreenTriangle};
use crate::stages::{Stage, Stages};
use crate::varyings::Interpolation;
use crate::viewport::pixel_row_of_image_row;

/// One number, flag or list of them in a step.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Yes or no.
    Bool(bool),
    /// Several yes-or-nos (one per edge, say).
    Bools(Vec<bool>),
    /// A whole number (an index).
    Int(i64),
    /// Whole numbers (vertex indices, a texel, an 8-bit colour).
    Ints(Vec<i64>),
    /// A number.
    Number(f32),
    /// A vector.
    Vector(Vec<f32>),
    /// A matrix or a list of points, one row each.
    Rows(Vec<Vec<f32>>),
    /// Words.
    Text(String),
}

impl From<Vec3> for Value {
    fn from(v: Vec3) -> Value {
        Value::Vector(v.to_array().to_vec())
    }
}

impl From<Vec2> for Value {
    fn from(v: Vec2) -> Value {
        Value::Vector(v.to_array().to_vec())
    }
}

impl From<f32> for Value {
    fn from(v: f32) -> Value {
        Value::Number(v)
    }
}

impl From<bool> for Value {
    fn from(v: bool) -> Value {
        Value::Bool(v)
    }
}

impl std::fmt::Display for Value {
    /// On one line, as the comparison quotes it: `0.200000, 0.150000, 0.125000`, `yes`.
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&report::inline(self))
    }
}

/// A matrix as its four rows (glam stores columns).
fn rows(m: Mat4) -> Value {
    Value::Rows((0..4).map(|r| m.row(r).to_array().to_vec()).collect())
}

/// One step of the pipeline at the pixel: its name and formula tag, the function of
/// [`Stages`] that computes it (if a learner writes one), and its named values in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// What it is, e.g. `perspective weights`.
    pub name: &'static str,
    /// The formula tag, e.g. `3.2`.
    pub tag: Option<&'static str>,
    /// The stage function that computes it.
    pub function: Option<Stage>,
    /// Its values, in order.
    pub values: Vec<(&'static str, Value)>,
}

impl Step {
    fn new(name: &'static str, tag: Option<&'static str>, function: Option<Stage>) -> Step {
        Step { name, tag, function, values: Vec::new() }
    }

    fn of(function: Stage) -> Step {
        let name = match function {
            Stage::Viewport => "viewport",
            Stage::Perspective => "perspective",
            Stage::Barycentric => "barycentric",
            Stage::Inside => "inside",
            Stage::DepthTest => "depth test",
            Stage::PerspectiveWeights => "perspective weights",
            Stage::Ambient => "ambient",
            Stage::Diffuse => "diffuse",
            Stage::Specular => "specular",
            Stage::TexelIndex => "texel index",
            Stage::Tbn => "tbn",
            Stage::PerturbedNormal => "perturbed normal",
            Stage::DisplacedPoint => "displaced point",
        };
        Step::new(name, function.tag(), Some(function))
    }

    fn with(mut self, key: &'static str, value: impl Into<Value>) -> Step {
        self.values.push((key, value.into()));
        self
    }

    /// The value named `key`.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.values.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// The step's heading: `perspective weights (3.2)`.
    pub fn heading(&self) -> String {
        match self.tag {
            Some(tag) => format!("{} ({tag})", self.name),
            None => self.name.to_string(),
        }
    }
}

/// An arrow of the close-up: a view-space direction at the shading point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrow {
    /// Its label: `n`, `l₁`, `v`, `h₁`, `t`, `b`, `n′`.
    pub label: &'static str,
    /// The direction in view space (x right, y up, as on screen).
    pub dir: Vec3,
}

/// The geometry the close-up draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The pixel in screen coordinates (column, row counted from the bottom).
    pub screen_pixel: (u32, u32),
    /// Each candidate: its triangle, its screen points, whether it covers the pixel.
    pub candidates: Vec<(usize, [Vec2; 3], bool)>,
    /// The winning triangle.
    pub winner: Option<usize>,
    /// The shading vectors, in the order they were met.
    pub arrows: Vec<Arrow>,
}

/// The trace of one pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The pixel: column, row of the written image (row 0 at the top).
    pub pixel: (u32, u32),
    /// The image's width and height.
    pub size: (u32, u32),
    /// The shader.
    pub shader: Shader,
    /// The interpolation.
    pub interpolation: Interpolation,
    /// Whether a triangle covers the pixel (won its depth test).
    pub covered: bool,
    /// The triangle whose fragment was shaded.
    pub triangle: Option<usize>,
    /// The linear colour the framebuffer holds.
    pub linear: Vec3,
    /// The 8-bit colour written to the PNG.
    pub colour: [u8; 3],
    /// Every step, in order.
    pub steps: Vec<Step>,
    /// What the close-up draws.
    pub geometry: Geometry,
}

/// Traces image pixel `(x, y)` (column, row from the top) of the frame
/// [`crate::games101::render_with`] draws with the same arguments.
pub fn trace<S: Stages + ?Sized>(
    stages: &S,
    shader: Shader,
    inputs: Inputs,
    frame: &Frame,
    (x, y): (u32, u32),
) -> Result<Trace> {
    let (width, height) = (frame.width, frame.height);
    if x >= width || y >= height {
        return Err(outside(x as i64, y as i64, (width, height)));
    }
    let scene = setup(stages, shader, inputs, frame)?;
    let j = pixel_row_of_image_row(y, height);
    let centre = crate::raster::pixel_centre(x, j);
    let probe = probe(stages, (width, height), scene.triangles(), &scene.settings, (x, j));
    let mut steps = vec![
        Step::new("pixel", Some("1.6"), None)
            .with("image pixel", Value::Ints(vec![x as i64, y as i64]))
            .with("screen pixel", Value::Ints(vec![x as i64, j as i64]))
            .with("centre", centre),
        Step::new("matrices", Some("1.1"), None)
            .with("world_from_model", rows(scene.matrices.world_from_model))
            .with("view_from_world", rows(scene.matrices.view_from_world)),
        Step::of(Stage::Perspective)
            .with("clip_from_view", rows(matrices_with(stages, frame).clip_from_view)),
        Step::of(Stage::Viewport).with("screen_from_ndc", rows(stages.viewport(width, height))),
    ];
    if probe.candidates.is_empty() {
        steps.push(
            Step::new("bounding box", Some("2.5"), None)
                .with("candidates", Value::Int(0))
                .with("missed because", Value::Text(crate::t!("trace-note-no-box"))),
        );
    }
    steps.extend(candidate_steps(stages, &scene, centre, &probe.candidates));
    let mut recorder = record::StepRecorder::new(scene.shading.scene);
    let shaded = probe.with_fragment(stages, |frag| {
        let w = probe.winner().map_or(Vec3::NAN, |c| c.piece.w);
        recorder.steps.push(weights_step(frag, w, scene.settings.interpolation));
        recorder.steps.push(
            Step::new("interpolation", Some(interpolation_tag(scene.settings.interpolation)), None)
                .with("normal", frag.varyings.normal)
                .with("uv", frag.varyings.uv)
                .with("p_view", frag.varyings.p_view)
                .with("colour", frag.varyings.color),
        );
        (frag.triangle, shade(stages, &scene.shading, frag, &mut recorder))
    });
    let (triangle, linear, normal_ok) = match shaded {
        Some((t, Some(c))) => (Some(t), c, true),
        Some((t, None)) => (Some(t), BAD_NORMAL, false),
        None => (None, CLEAR_COLOUR, true),
    };
    steps.append(&mut recorder.steps);
    let colour = to_rgb8(linear);
    let mut last = Step::new("colour", None, None)
        .with("linear", linear)
        .with("rgb", Value::Ints(colour.iter().map(|&c| c as i64).collect()));
    if triangle.is_none() {
        last = last.with("note", Value::Text(crate::t!("trace-note-background")));
    } else if !normal_ok {
        last = last.with("note", Value::Text(crate::t!("trace-note-black")));
    }
    steps.push(last);
    let geometry = Geometry {
        screen_pixel: (x, j),
        candidates: probe
            .candidates
            .iter()
            .map(|c| (c.triangle, c.piece.screen.points(), c.covered.is_some()))
            .collect(),
        winner: triangle,
        arrows: recorder.arrows,
    };
    Ok(Trace {
        pixel: (x, y),
        size: (width, height),
        shader,
        interpolation: frame.interpolation,
        covered: triangle.is_some(),
        triangle,
        linear,
        colour,
        steps,
        geometry,
    })
}

/// The one-line error for a pixel outside the image.
pub fn outside(x: i64, y: i64, (width, height): (u32, u32)) -> TutorError {
    TutorError::Invalid(crate::t!(
        "trace-outside-image",
        x = x,
        y = y,
        width = width,
        height = height,
        last_column = width - 1,
        last_row = height - 1
    ))
}

/// The candidates' steps, grouped by stage in the draw's order: every candidate's vertex stage,
/// then every candidate's screen vertices, and so on to the depth tests of those that cover it.
fn candidate_steps<S: Stages + ?Sized>(
    stages: &S,
    scene: &Setup,
    centre: Vec2,
    candidates: &[Candidate],
) -> Vec<Step> {
    let about = |step: Step, c: &Candidate| step.with("triangle", Value::Int(c.triangle as i64));
    let points = |p: &[Vec3; 3]| Value::Rows(p.iter().map(|v| v.to_array().to_vec()).collect());
    let groups: [&dyn Fn(&Candidate) -> Option<Step>; 7] = [
        &|c| {
            let indices = scene.mesh.triangles[c.triangle].iter().map(|&i| i as i64).collect();
            let p_clip = c.clip.iter().map(|v| v.p_clip.to_array().to_vec()).collect();
            Some(
                about(Step::new("vertex stage", Some("1.1"), None), c)
                    .with("vertices", Value::Ints(indices))
                    .with("p_clip", Value::Rows(p_clip))
                    .with("clipped", c.clipped),
            )
        },
        &|c| {
            let step = about(Step::new("screen vertices", Some("1.7"), None), c);
            Some(step.with("p_screen", points(&c.piece.screen.v)).with("w", c.piece.w))
        },
        &|c| {
            let r = c.rect;
            Some(
                about(Step::new("bounding box", Some("2.5"), None), c)
                    .with("columns", Value::Ints(vec![r.x0 as i64, r.x1 as i64]))
                    .with("screen rows", Value::Ints(vec![r.y0 as i64, r.y1 as i64])),
            )
        },
        &|c| {
            Some(
                about(Step::new("edge functions", Some("2.1"), None), c)
                    .with("E12 E20 E01", c.piece.screen.edge_values(centre))
                    .with("2A", c.piece.screen.area2),
            )
        },
        &|c| {
            // What the draw's coverage handed out where it covers, else the stage's own answer.
            let bary = c.covered.unwrap_or_else(|| stages.barycentric(c.piece.screen.points(), centre));
            Some(about(Step::of(Stage::Barycentric), c).with("α β γ", bary))
        },
        &|c| {
            let step = about(Step::of(Stage::Inside), c)
                .with("top or left", Value::Bools(c.piece.screen.top_left().to_vec()))
                .with("covered", c.covered.is_some());
            Some(match c.covered {
                Some(_) => step,
                None => step.with("missed because", Value::Text(why_missed(&c.piece.screen, centre))),
            })
        },
        &|c| {
            let d = c.depth?;
            Some(
                about(Step::of(Stage::DepthTest), c)
                    .with("z_ndc", d.z_ndc)
                    .with("stored", d.stored)
                    .with("passes", d.passed),
            )
        },
    ];
    groups.iter().flat_map(|make| candidates.iter().filter_map(make)).collect()
}

fn interpolation_tag(mode: Interpolation) -> &'static str {
    match mode {
        Interpolation::Naive => "3.1",
        Interpolation::PerspectiveCorrect => "3.2",
    }
}

fn weights_step(frag: &crate::raster::Fragment, w: Vec3, mode: Interpolation) -> Step {
    let step = match mode {
        Interpolation::PerspectiveCorrect => Step::of(Stage::PerspectiveWeights),
        Interpolation::Naive => Step::new("screen weights", Some("3.1"), None),
    };
    step.with("triangle", Value::Int(frag.triangle as i64))
        .with("w", w)
        .with("α β γ", frag.bary_screen)
        .with("weights", frag.bary)
        .with("Z (3.3)", frag.view_depth)
}

/// Why the pixel centre `p` is not covered by `tri`, edge by edge, by (2.3).
fn why_missed(tri: &ScreenTriangle, p: Vec2) -> String {
    const EDGES: [&str; 3] = ["E12 (v1→v2)", "E20 (v2→v0)", "E01 (v0→v1)"];
    let e = tri.edge_values(p) * tri.area2.signum();
    let own = tri.top_left();
    let reasons: Vec<String> = (0..3)
        .filter_map(|k| {
            if e[k] < 0.0 {
                Some(crate::t!("trace-missed-outside", edge = EDGES[k]))
            } else if e[k] == 0.0 && !own[k] {
                Some(crate::t!("trace-missed-on-edge", edge = EDGES[k]))
            } else {
                None
            }
        })
        .collect();
    if reasons.is_empty() {
        crate::t!("trace-missed-inside")
    } else {
        reasons.join("; ")
    }
}
