//! `tutor render`: one whole frame with one shader, in the GAMES101 Assignment 3 scene.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;

use crate::games101::{render, render_with, Frame, Inputs, Shader};
use crate::learner::{Functions, Mine};
use crate::mesh::Mesh;
use crate::practice::within;
use crate::report::{png_bytes_rgb, write_atomic};
use crate::stages::Stage;
use crate::texture::Texture;
use crate::varyings::Interpolation;

/// The files of the assignment inside a GAMES101 data folder.
pub const SPOT_MODEL: &str = "spot_triangulated_good.obj";
/// The colour texture.
pub const SPOT_TEXTURE: &str = "spot_texture.png";
/// The height map.
pub const SPOT_HEIGHT_MAP: &str = "hmap.jpg";

/// What to render.
#[derive(Clone, Debug)]
pub struct RenderArgs {
    /// The shader.
    pub shader: Shader,
    /// The model (default: `--data`'s Spot, else the tutor's sphere).
    pub model: Option<PathBuf>,
    /// The colour texture.
    pub texture: Option<PathBuf>,
    /// The height map.
    pub height_map: Option<PathBuf>,
    /// A folder with the assignment's files (model, texture, height map).
    pub data: Option<PathBuf>,
    /// The frame: size, angle, interpolation.
    pub frame: Frame,
    /// The PNG to write.
    pub out: PathBuf,
}

/// What a render did, for the terminal.
#[derive(Clone, Debug)]
pub struct RenderSummary {
    /// The image written.
    pub out: PathBuf,
    /// One line per fact.
    pub lines: Vec<String>,
}

fn pick(given: &Option<PathBuf>, data: &Option<PathBuf>, in_data: &str, asset: &str) -> PathBuf {
    given.clone().unwrap_or_else(|| match data {
        Some(d) => d.join(in_data),
        None => crate::lesson::assets_dir().join(asset),
    })
}

/// The one line `render --mine` says first: which stages were the learner's and which the
/// reference's.
pub fn stages_line(mine: &Mine) -> String {
    let name = |s: Stage| match s.tag() {
        Some(tag) => format!("{} ({tag})", s.function()),
        None => s.function().to_string(),
    };
    let theirs: Vec<String> = mine.theirs().iter().map(name).collect();
    let reference: Vec<String> = mine.theirs().complement().iter().map(name).collect();
    let not_compiling = std::env::var(crate::runner::NOT_COMPILING_VAR).unwrap_or_default();
    let broken = if not_compiling.is_empty() {
        String::new()
    } else {
        let files: Vec<String> = not_compiling
            .split(',')
            .filter_map(|n| n.parse().ok())
            .map(crate::runner::learner_file)
            .collect();
        format!(" ({} do not compile)", files.join(", "))
    };
    if theirs.is_empty() {
        format!("stages        none of yours yet{broken}: every stage is the reference's, so this is the reference image")
    } else if reference.is_empty() {
        format!("stages        every stage is yours: {}", theirs.join(", "))
    } else {
        format!(
            "stages        yours: {}; the reference's: {}{broken}",
            theirs.join(", "),
            reference.join(", ")
        )
    }
}

/// Loads the inputs, renders with the reference's stages — or with the learner's `functions`
/// where they have written them, within `limit` — and writes the PNG.
pub fn run(
    args: &RenderArgs,
    functions: Option<Functions>,
    limit: Duration,
) -> anyhow::Result<RenderSummary> {
    let started = Instant::now();
    let model = pick(&args.model, &args.data, SPOT_MODEL, "sphere.obj");
    let mesh = Mesh::load(&model)?;
    let load = |p: PathBuf| Texture::load(&p);
    let texture = match args.shader {
        Shader::Texture => Some(load(pick(&args.texture, &args.data, SPOT_TEXTURE, "bricks.png"))?),
        _ => None,
    };
    let height_map = match args.shader {
        Shader::Bump | Shader::Displacement => {
            Some(load(pick(&args.height_map, &args.data, SPOT_HEIGHT_MAP, "bricks_height.png"))?)
        }
        _ => None,
    };
    let inputs = Inputs { mesh: &mesh, texture: texture.as_ref(), height_map: height_map.as_ref() };
    let loaded = started.elapsed();
    let mut lines = Vec::new();
    let rendered = match functions {
        None => render(args.shader, inputs, &args.frame)?,
        Some(functions) => {
            let mine =
                within(limit, move || Mine::written(functions)).map_err(|c| anyhow::anyhow!(c.message()))?;
            lines.push(stages_line(&mine));
            let (shader, frame) = (args.shader, args.frame);
            let owned = (mesh.clone(), texture.clone(), height_map.clone());
            let job = move || {
                let inputs =
                    Inputs { mesh: &owned.0, texture: owned.1.as_ref(), height_map: owned.2.as_ref() };
                render_with(&mine, shader, inputs, &frame).map_err(|e| e.to_string())
            };
            match within(limit, job) {
                Ok(result) => result.map_err(|e| anyhow::anyhow!(e))?,
                Err(caught) => anyhow::bail!("{}", caught.message()),
            }
        }
    };
    let drawn = started.elapsed() - loaded;
    let img = rendered.framebuffer.to_image();
    write_atomic(&args.out, &png_bytes_rgb(&img)).with_context(|| "the image was not written")?;
    let s = &rendered.stats;
    lines.extend([
        format!("shader        {}", args.shader.name()),
        format!("model         {} ({} triangles)", model.display(), mesh.triangles.len()),
        format!(
            "frame         {}x{}, angle {}°, {} interpolation",
            args.frame.width,
            args.frame.height,
            args.frame.angle,
            match args.frame.interpolation {
                Interpolation::Naive => "naive",
                Interpolation::PerspectiveCorrect => "perspective-correct",
            }
        ),
        format!("covered       {} pixels", rendered.framebuffer.covered_count()),
        format!("time          load {:.1} ms, render {:.1} ms", ms(loaded), ms(drawn)),
    ]);
    if s.skipped() > 0 || s.clipped > 0 {
        lines.push(format!(
            "triangles     {} skipped ({} non-finite, {} degenerate, {} behind the near plane), {} clipped",
            s.skipped(),
            s.non_finite,
            s.degenerate,
            s.behind_near,
            s.clipped
        ));
    }
    if rendered.bad_normals > 0 {
        lines.push(format!(
            "warning       {} pixels had a zero or non-finite normal and were drawn black; check the model's vn lines",
            rendered.bad_normals
        ));
    }
    if rendered.framebuffer.covered_count() == 0 {
        lines.push(
            "warning       nothing was drawn: the model is outside the view (try another --angle or model)"
                .into(),
        );
    }
    Ok(RenderSummary { out: args.out.clone(), lines })
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The default data folder: `$TUTOR_GAMES101_DIR` when it is set.
pub fn data_from_env() -> Option<PathBuf> {
    std::env::var_os("TUTOR_GAMES101_DIR").map(PathBuf::from).filter(|p| Path::new(p).is_dir())
}
