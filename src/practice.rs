//! Learner mode. Each lesson names the functions that make its stage; the learner writes their
//! own versions in `learner/`, and the lesson's exercise checks and picture take either the
//! reference versions (the lessons' own code) or the learner's, through one table of function
//! pointers, [`Implementation`]. A `todo!()` or a panic in the learner's code is caught and
//! reported as a message, never as a panic trace.

use crate::stages::Reference;
use std::cell::RefCell;
use std::fmt::Write as _;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Once;

use glam::{Mat3, Mat4, Vec2, Vec3};

use crate::compare::{diff_image, diff_stats};
use crate::figure::{panels, with_colorbar, Panel};
use crate::lesson::{Figure, Lesson, Number, Outcome, RunContext};
use crate::shading::Light;

/// The functions of every lesson's stage. The reference table is built from the lessons'
/// code, the learner's from `learner/`; a test swaps one entry for a deliberately wrong one.
#[derive(Clone, Copy)]
pub struct Implementation {
    /// Whose functions these are, for captions: "reference", "yours", or a test's name.
    pub label: &'static str,
    /// Lesson 1 (1.6): `viewport(width, height)`, NDC → screen pixels, y up, z kept.
    pub viewport: fn(u32, u32) -> Mat4,
    /// Lesson 1 (1.5): `perspective(fov_y_degrees, aspect, near, far)`, view → clip.
    pub perspective: fn(f32, f32, f32, f32) -> Mat4,
    /// Lesson 2 (2.3): `inside(triangle, p)`, the coverage test with the top-left rule.
    pub inside: fn([Vec2; 3], Vec2) -> bool,
    /// Lesson 2 (2.2): `barycentric(triangle, p)`, (α, β, γ) of p.
    pub barycentric: fn([Vec2; 3], Vec2) -> Vec3,
    /// Lesson 2: `depth_test(z, stored_z)`, whether the new fragment wins.
    pub depth_test: fn(f32, f32) -> bool,
    /// Lesson 3 (3.2): `perspective_weights(screen_weights, clip_w)`.
    pub perspective_weights: fn(Vec3, Vec3) -> Vec3,
    /// Lesson 4 (4.1): `ambient(ka, ambient_intensity)`.
    pub ambient: fn(Vec3, Vec3) -> Vec3,
    /// Lesson 4 (4.2): `diffuse(kd, light, p, n)`.
    pub diffuse: fn(Vec3, &Light, Vec3, Vec3) -> Vec3,
    /// Lesson 4 (4.3): `specular(ks, exponent, light, p, n, eye)`.
    pub specular: fn(Vec3, f32, &Light, Vec3, Vec3, Vec3) -> Vec3,
    /// Lesson 5 (5.1): `texel_index(uv, width, height)` → (column, row), row 0 at the top.
    pub texel_index: fn(Vec2, u32, u32) -> (u32, u32),
    /// Lesson 6 (6.4): `tbn(n)`, the course's frame [t b n] from the normal.
    pub tbn: fn(Vec3) -> Mat3,
    /// Lesson 6 (6.3): `perturbed_normal(tbn, dU, dV)`.
    pub perturbed_normal: fn(Mat3, f32, f32) -> Vec3,
    /// Lesson 7 (7.1): `displaced_point(p, n, n_bumped, kn, h)`.
    pub displaced_point: fn(Vec3, Vec3, Vec3, f32, f32) -> Vec3,
}

impl Implementation {
    /// The lessons' own functions.
    pub fn reference() -> Implementation {
        use crate::lessons::*;
        Implementation {
            label: "reference",
            viewport: lesson1_transforms::practice::viewport,
            perspective: lesson1_transforms::practice::perspective,
            inside: lesson2_coverage::practice::inside,
            barycentric: lesson2_coverage::practice::barycentric,
            depth_test: lesson2_coverage::practice::depth_test,
            perspective_weights: lesson3_interpolation::practice::perspective_weights,
            ambient: lesson4_blinn_phong::practice::ambient,
            diffuse: lesson4_blinn_phong::practice::diffuse,
            specular: lesson4_blinn_phong::practice::specular,
            texel_index: lesson5_texture::practice::texel_index,
            tbn: lesson6_bump::practice::tbn,
            perturbed_normal: lesson6_bump::practice::perturbed_normal,
            displaced_point: lesson7_displacement::practice::displaced_point,
        }
    }

    /// The learner's functions, from `learner/`.
    pub fn mine() -> Implementation {
        crate::learner::implementation()
    }
}

/// One function the learner writes.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    /// Its name in `learner/lessonN.rs`.
    pub function: &'static str,
    /// What it computes, with the formula's tag.
    pub what: &'static str,
}

/// One exercise check: a named check of the learner's functions with real numbers.
#[derive(Clone, Copy)]
pub struct PracticeCheck {
    /// A sentence in snake case, the same as its test's name.
    pub name: &'static str,
    /// What it pins down, in one line.
    pub about: &'static str,
    /// The check, run on the functions of `imp`.
    pub check: fn(&Implementation) -> Outcome,
}

/// A lesson's exercise: the functions to write, the checks, and the stage's picture.
#[derive(Clone, Copy)]
pub struct Exercise {
    /// The learner's file, relative to the repository, e.g. `learner/lesson3.rs`.
    pub file: &'static str,
    /// The functions in it.
    pub tasks: &'static [Task],
    /// How to start, for `tutor hint` before anything is written.
    pub start: &'static str,
    /// The checks, in teaching order.
    pub checks: fn() -> Vec<PracticeCheck>,
    /// The stage's picture drawn with the functions of an implementation.
    pub picture: fn(&Implementation, &RunContext) -> anyhow::Result<image::RgbImage>,
    /// What the picture shows.
    pub picture_caption: &'static str,
}

/// Where a caught panic came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Caught {
    /// A `todo!()` not yet replaced: the file (relative to the repository) and line.
    NotWritten {
        /// E.g. `learner/lesson3.rs`.
        file: String,
        /// The line of the `todo!()`.
        line: u32,
    },
    /// Any other panic.
    Panicked {
        /// Its message.
        message: String,
        /// `file:line`.
        location: String,
    },
}

impl Caught {
    /// The one-line message: `not written yet: open learner/lesson3.rs (perspective_weights, line 31)`.
    pub fn message(&self) -> String {
        match self {
            Caught::NotWritten { file, line } => {
                let function = function_at(&repository().join(file), *line)
                    .map(|f| format!("{f}, line {line}"))
                    .unwrap_or_else(|| format!("line {line}"));
                format!("not written yet: open {file} ({function})")
            }
            Caught::Panicked { message, location } => format!("your code panicked at {location}: {message}"),
        }
    }
}

thread_local! {
    /// `Some` while [`attempt`] runs on this thread: the panic caught, if any.
    static CAPTURE: RefCell<Option<Option<Caught>>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

/// Installs (once) a panic hook that records panics on threads inside [`attempt`] and passes
/// every other panic to the hook that was there before.
fn install_hook() {
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            let capturing = CAPTURE.with(|c| c.borrow().is_some());
            if !capturing {
                return previous(info);
            }
            let message = info.payload_as_str().unwrap_or("(no message)").to_string();
            let (file, line) = info.location().map(|l| (l.file().to_string(), l.line())).unwrap_or_default();
            let caught = match learner_relative(&file) {
                Some(file) if message.starts_with("not yet implemented") => Caught::NotWritten { file, line },
                _ => Caught::Panicked { message, location: format!("{}:{line}", tidy_path(&file)) },
            };
            CAPTURE.with(|c| *c.borrow_mut() = Some(Some(caught)));
        }));
    });
}

/// Runs `f`, catching a panic (a `todo!()` or any other) without printing it.
pub fn attempt<T>(f: impl FnOnce() -> T) -> Result<T, Caught> {
    install_hook();
    CAPTURE.with(|c| *c.borrow_mut() = Some(None));
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    let caught = CAPTURE.with(|c| c.borrow_mut().take()).flatten();
    result.map_err(|_| {
        caught.unwrap_or(Caught::Panicked { message: "(unknown panic)".into(), location: "?".into() })
    })
}

/// `learner/lesson3.rs` from a compiled path such as `src/../learner/lesson3.rs`.
fn learner_relative(file: &str) -> Option<String> {
    let file = file.replace('\\', "/");
    file.find("learner/").map(|k| file[k..].to_string())
}

fn tidy_path(file: &str) -> String {
    learner_relative(file).unwrap_or_else(|| file.replace("src/../", ""))
}

/// The repository the tutor was built from (where `learner/` is).
pub fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The name of the function whose body holds `line` in the source file `path`.
pub fn function_at(path: &Path, line: u32) -> Option<String> {
    let source = std::fs::read_to_string(path).ok()?;
    source.lines().take(line as usize).filter_map(|l| fn_name(l)).last()
}

fn fn_name(line: &str) -> Option<String> {
    let rest = line.trim_start().strip_prefix("pub ").unwrap_or(line.trim_start()).strip_prefix("fn ")?;
    let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
    Some(rest[..end].to_string())
}

/// The result of one exercise check.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// It ran; the outcome says whether it passed.
    Ran(Outcome),
    /// The code under test stopped: not written yet, or it panicked.
    Stopped(Caught),
}

impl Verdict {
    /// Whether it passed.
    pub fn passed(&self) -> bool {
        matches!(self, Verdict::Ran(o) if o.passed)
    }

    /// Whether a function it needs is still `todo!()`.
    pub fn not_written(&self) -> bool {
        matches!(self, Verdict::Stopped(Caught::NotWritten { .. }))
    }
}

/// Runs one check on `imp`.
pub fn run_check(check: &PracticeCheck, imp: &Implementation) -> Verdict {
    match attempt(|| (check.check)(imp)) {
        Ok(outcome) => Verdict::Ran(outcome),
        Err(caught) => Verdict::Stopped(caught),
    }
}

/// Where a lesson stands for the learner's code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Every function is still `todo!()`, or it has not been checked.
    NotStarted,
    /// Some check fails or stops.
    Failing,
    /// Every check passes.
    Passing,
}

impl State {
    /// As `tutor list` shows it.
    pub fn word(self) -> &'static str {
        match self {
            State::NotStarted => "not started",
            State::Failing => "failing",
            State::Passing => "passing",
        }
    }
}

/// The checks of one lesson run on one implementation.
pub struct Report {
    /// The checks with their verdicts, in order.
    pub results: Vec<(PracticeCheck, Verdict)>,
}

impl Report {
    /// Runs every check of `exercise` on `imp`.
    pub fn run(exercise: &Exercise, imp: &Implementation) -> Report {
        Report { results: (exercise.checks)().into_iter().map(|c| (c, run_check(&c, imp))).collect() }
    }

    /// Checks passed.
    pub fn passed(&self) -> usize {
        self.results.iter().filter(|(_, v)| v.passed()).count()
    }

    /// The lesson's state.
    pub fn state(&self) -> State {
        if self.results.iter().all(|(_, v)| v.passed()) {
            State::Passing
        } else if self.results.iter().all(|(_, v)| v.not_written()) {
            State::NotStarted
        } else {
            State::Failing
        }
    }

    /// The first check that did not pass.
    pub fn first_failure(&self) -> Option<&(PracticeCheck, Verdict)> {
        self.results.iter().find(|(_, v)| !v.passed())
    }

    /// The report as `tutor check --mine` prints it.
    pub fn text(&self) -> String {
        let mut s = String::new();
        for (c, v) in &self.results {
            match v {
                Verdict::Ran(o) if o.passed => {
                    let _ = writeln!(s, "  PASS  {}  ({}: {})", c.name, o.actual, c.about);
                }
                Verdict::Ran(o) => {
                    let _ = writeln!(s, "  FAIL  {}  — {}", c.name, c.about);
                    let _ = writeln!(s, "        input:    {}", o.input);
                    let _ = writeln!(s, "        expected: {}", o.expected);
                    let _ = writeln!(s, "        actual:   {}", o.actual);
                    let _ = writeln!(s, "        hint:     {}", o.hint);
                }
                Verdict::Stopped(caught @ Caught::NotWritten { .. }) => {
                    let _ = writeln!(s, "  TODO  {}  — {}", c.name, caught.message());
                }
                Verdict::Stopped(caught) => {
                    let _ = writeln!(s, "  FAIL  {}  — {}", c.name, c.about);
                    let _ = writeln!(s, "        {}", caught.message());
                    let _ = writeln!(
                        s,
                        "        hint:     a panic is a bug in your function; the line above says where"
                    );
                }
            }
        }
        s
    }
}

/// The picture drawn with `imp` (the learner's functions) beside the reference's and their
/// difference, as one figure; and whether `imp`'s picture stopped (not written, or a panic).
pub fn comparison_figure(
    lesson: &dyn Lesson,
    imp: &Implementation,
    ctx: &RunContext,
) -> anyhow::Result<(Figure, Result<(), Caught>)> {
    let exercise = lesson.exercise();
    let reference = (exercise.picture)(&Implementation::reference(), ctx)?;
    let mine = match attempt(|| (exercise.picture)(imp, ctx)) {
        Ok(picture) => Ok(picture?),
        Err(caught) => Err(caught),
    };
    let file = format!("{}_yours_vs_reference.png", lesson.id());
    let title = "Your functions against the reference";
    let (panel, diff, numbers, stopped) = match mine {
        Ok(img) => {
            let stats = diff_stats(&img, &reference, 8);
            let differing = img.pixels().zip(reference.pixels()).filter(|(p, q)| p != q).count();
            let numbers = vec![
                Number::new("PSNR yours vs reference", format_psnr(stats.psnr)),
                Number::new("pixels within 8/255", format!("{:.4}", stats.share_within_all)),
                Number::new("pixels that differ at all", differing),
            ];
            let diff = with_colorbar(&diff_image(&img, &reference), (0.0, 32.0), "|Δ| /255");
            (Panel::rgb(&img, caption_of(imp, &exercise)), diff, numbers, Ok(()))
        }
        Err(caught) => {
            let blank = image::RgbImage::from_pixel(
                reference.width(),
                reference.height(),
                image::Rgb(crate::figure::BACKGROUND),
            );
            let msg = caught.message();
            let diff = with_colorbar(&blank, (0.0, 32.0), "|Δ| /255");
            (Panel::rgb(&blank, msg), diff, Vec::new(), Err(caught))
        }
    };
    let picture = panels(&[panel, Panel::rgb(&reference, "reference"), Panel::new(diff, "difference")], 3);
    let caption = format!(
        "{} Left: drawn with your functions from {}; middle: the same with the reference functions; right: the largest channel difference per pixel (black = equal, pale yellow = 32/255 or more).",
        exercise.picture_caption, exercise.file
    );
    Ok((Figure::png(file, title, caption, &[], numbers, picture), stopped))
}

/// "yours (learner/lesson3.rs)", or a test's label.
fn caption_of(imp: &Implementation, exercise: &Exercise) -> String {
    if imp.label == "yours" {
        format!("yours ({})", exercise.file)
    } else {
        imp.label.to_string()
    }
}

fn format_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "∞ (identical)".into()
    } else {
        format!("{psnr:.2} dB")
    }
}

/// What a hint search found: the first suspect whose value matches the learner's.
pub fn suspect<'a, T>(
    actual: &T,
    suspects: &[(T, &'a str)],
    same: impl Fn(&T, &T) -> bool,
) -> Option<&'a str> {
    suspects.iter().find(|(value, _)| same(actual, value)).map(|(_, hint)| *hint)
}

/// Whether two vectors agree to `tol` on every component (and are finite).
pub fn close3(a: Vec3, b: Vec3, tol: f32) -> bool {
    a.is_finite() && b.is_finite() && (a - b).abs().max_element() <= tol
}

/// Whether two 3×3 matrices agree to `tol` on every entry.
pub fn close_mat3(a: &Mat3, b: &Mat3, tol: f32) -> bool {
    a.to_cols_array().iter().zip(b.to_cols_array()).all(|(x, y)| x.is_finite() && (x - y).abs() <= tol)
}

/// Formats a vector for a message.
pub fn v3(v: Vec3) -> String {
    format!("({:.6}, {:.6}, {:.6})", v.x, v.y, v.z)
}

/// Formats a 2-vector for a message.
pub fn v2(v: Vec2) -> String {
    format!("({:.6}, {:.6})", v.x, v.y)
}

/// Formats a 4×4 matrix on one line, row by row.
pub fn mat4_rows(m: &Mat4) -> String {
    let r = m.transpose().to_cols_array_2d();
    let row = |r: [f32; 4]| format!("[{:.4} {:.4} {:.4} {:.4}]", r[0], r[1], r[2], r[3]);
    format!("{} {} {} {}", row(r[0]), row(r[1]), row(r[2]), row(r[3]))
}

/// Formats a 3×3 matrix on one line, column by column.
pub fn mat3_cols(m: &Mat3) -> String {
    let c = m.to_cols_array_2d();
    let col = |c: [f32; 3]| format!("({:.4}, {:.4}, {:.4})", c[0], c[1], c[2]);
    format!("columns {} {} {}", col(c[0]), col(c[1]), col(c[2]))
}

/// The progress file: each lesson's state for the learner's code, as the last check left it.
pub mod progress {
    use std::collections::BTreeMap;
    use std::path::PathBuf;

    use super::State;

    /// One lesson's entry.
    #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    pub struct Entry {
        /// Where it stands.
        pub state: State,
        /// Checks passed.
        pub passed: usize,
        /// Checks in all.
        pub total: usize,
    }

    /// `$TUTOR_STATE`, or `.tutor/progress.json` in the repository.
    pub fn path() -> PathBuf {
        std::env::var_os("TUTOR_STATE")
            .map(PathBuf::from)
            .unwrap_or_else(|| super::repository().join(".tutor").join("progress.json"))
    }

    /// Every lesson's entry; an unreadable or missing file reads as empty (every lesson not
    /// started), since the next check rewrites it.
    pub fn load() -> BTreeMap<String, Entry> {
        std::fs::read(path()).ok().and_then(|b| serde_json::from_slice(&b).ok()).unwrap_or_default()
    }

    /// Records `lesson`'s entry.
    pub fn record(lesson: &str, entry: Entry) -> std::io::Result<()> {
        let mut all = load();
        all.insert(lesson.to_string(), entry);
        let p = path();
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let json = serde_json::to_string_pretty(&all).expect("the progress map serializes");
        crate::report::write_atomic(&p, json.as_bytes()).map_err(|e| match e {
            crate::TutorError::Write { cause, .. } => cause,
            other => std::io::Error::other(other.to_string()),
        })
    }
}

/// The course's frame of `mesh` with the matrices `m` (every vertex coloured as in the
/// course), each covered pixel shaded by `shade` with its fragment and its re-normalized
/// normal; black where the normal is zero.
pub fn course_picture(
    mesh: &crate::mesh::Mesh,
    m: &crate::pipeline::Matrices,
    (width, height): (u32, u32),
    mut shade: impl FnMut(&crate::raster::Fragment, Vec3) -> Vec3,
) -> image::RgbImage {
    let mut vertices = crate::pipeline::vertex_stage(mesh, m);
    for v in &mut vertices {
        v.varyings.color = crate::games101::VERTEX_COLOR;
    }
    let mut fb = crate::framebuffer::Framebuffer::new(width, height);
    let settings = crate::raster::RasterSettings::default();
    crate::raster::draw(
        &Reference,
        &mut fb,
        crate::pipeline::triangles(mesh, &vertices),
        &settings,
        |frag| {
            let n = frag.varyings.normal.normalize();
            if n.is_finite() {
                shade(frag, n)
            } else {
                Vec3::ZERO
            }
        },
    );
    fb.to_image()
}
