//! `tutor render`: one whole frame with one shader, in the GAMES101 Assignment 3 scene.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;

use crate::games101::{render, Frame, Inputs, Shader};
use crate::mesh::Mesh;
use crate::report::{png_bytes_rgb, write_atomic};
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

/// Loads the inputs, renders and writes the PNG.
pub fn run(args: &RenderArgs) -> anyhow::Result<RenderSummary> {
    let started = Instant::now();
    crate::budget::check_pixels(args.frame.width, args.frame.height, "use a smaller --size")?;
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
    let rendered = render(args.shader, inputs, &args.frame)?;
    let drawn = started.elapsed() - loaded;
    let img = rendered.framebuffer.to_image();
    write_atomic(&args.out, &png_bytes_rgb(&img)).with_context(|| "the image was not written")?;
    let s = &rendered.stats;
    let mut lines = vec![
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
    ];
    if s.skipped() > 0 || s.clipped > 0 {
        lines.push(format!(
            "triangles     {} skipped ({} non-finite, {} degenerate, {} behind the near plane, {} beyond the far plane, {} outside the view volume), {} clipped",
            s.skipped(),
            s.non_finite,
            s.degenerate,
            s.behind_near,
            s.beyond_far,
            s.outside,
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
