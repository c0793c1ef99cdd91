//! Clip-space scene files (the README's "Your own triangles: the clip-space scene format"): triangles given directly in clip space, read by
//! `tutor raster` and lesson 2's `--scene`.

use std::path::{Path, PathBuf};

use glam::Vec4;
use serde::Deserialize;

use crate::error::{Result, TutorError};
use crate::raster::ClipVertex;
use crate::varyings::Varyings;

/// A loaded scene.
#[derive(Clone, Debug)]
pub struct SceneFile {
    /// Where it came from.
    pub path: PathBuf,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Triangles in clip space; `attr` in `varyings.attr` (and u, v = attr[0], attr[1] in `varyings.uv`).
    pub triangles: Vec<[ClipVertex; 3]>,
    /// The texture's path, resolved against the scene file's folder.
    pub texture: Option<PathBuf>,
}

#[derive(Deserialize)]
struct RawVertex {
    clip: Vec<f64>,
    #[serde(default)]
    attr: Vec<f64>,
}

#[derive(Deserialize)]
struct RawScene {
    width: Option<u64>,
    height: Option<u64>,
    /// Kept as JSON values so that a malformed vertex is reported with its triangle's index.
    triangles: Option<Vec<serde_json::Value>>,
    texture: Option<String>,
}

impl SceneFile {
    /// Reads and checks a scene file; errors name the file, the triangle and what is wrong.
    pub fn load(path: &Path) -> Result<SceneFile> {
        let bytes = crate::budget::read_within(path, crate::budget::MAX_SCENE_BYTES, "budget-kind-scene")?;
        let text = String::from_utf8(bytes)
            .map_err(|_| TutorError::Scene { path: path.to_path_buf(), what: crate::t!("scene-not-utf8") })?;
        SceneFile::parse(path, &text)
    }

    /// Parses scene JSON `text` (as if read from `path`).
    pub fn parse(path: &Path, text: &str) -> Result<SceneFile> {
        let err = |what: String| TutorError::Scene { path: path.to_path_buf(), what };
        let raw: RawScene =
            serde_json::from_str(text).map_err(|e| err(crate::t!("scene-not-json", cause = e)))?;
        let side = |v: Option<u64>, name: &str| -> Result<u32> {
            let v = v.ok_or_else(|| err(crate::t!("scene-missing-side", name = name)))?;
            if v == 0 || v > 8192 {
                return Err(err(crate::t!("scene-side-range", name = name, value = v)));
            }
            Ok(v as u32)
        };
        let width = side(raw.width, "width")?;
        let height = side(raw.height, "height")?;
        crate::budget::check_pixels(width, height, &crate::t!("scene-smaller-size"))
            .map_err(|e| err(e.to_string()))?;
        let raw_tris = raw.triangles.ok_or_else(|| err(crate::t!("scene-missing-triangles")))?;
        crate::budget::check_triangles(path, raw_tris.len() as u64)?;
        let mut triangles = Vec::with_capacity(raw_tris.len());
        for (t, tri) in raw_tris.into_iter().enumerate() {
            let tri: Vec<RawVertex> = serde_json::from_value(tri)
                .map_err(|e| err(crate::t!("scene-bad-triangle", t = t, cause = e)))?;
            if tri.len() != 3 {
                return Err(err(crate::t!("scene-not-three", t = t, found = tri.len())));
            }
            let mut verts = [ClipVertex::default(); 3];
            for (k, v) in tri.iter().enumerate() {
                if v.clip.len() != 4 {
                    return Err(err(crate::t!("scene-clip-length", t = t, k = k, found = v.clip.len())));
                }
                if v.attr.len() > 4 {
                    return Err(err(crate::t!("scene-attr-length", t = t, k = k, found = v.attr.len())));
                }
                // JSON numbers are f64; one beyond f32's range (say 1e39) would silently become ∞.
                let to_f32 = |x: f64, what: &str, i: usize| -> Result<f32> {
                    let y = x as f32;
                    if y.is_finite() {
                        Ok(y)
                    } else {
                        Err(err(crate::t!(
                            "scene-not-f32",
                            t = t,
                            k = k,
                            what = what,
                            i = i,
                            x = format!("{x:e}")
                        )))
                    }
                };
                let mut attr = [0f32; 4];
                for (i, (a, x)) in attr.iter_mut().zip(&v.attr).enumerate() {
                    *a = to_f32(*x, "attr", i)?;
                }
                let c = |i: usize| to_f32(v.clip[i], "clip", i);
                let clip = Vec4::new(c(0)?, c(1)?, c(2)?, c(3)?);
                let attr = Vec4::from(attr);
                verts[k] = ClipVertex {
                    p_clip: clip,
                    varyings: Varyings { uv: attr.truncate().truncate(), attr, ..Default::default() },
                };
            }
            triangles.push(verts);
        }
        let texture = raw.texture.map(|t| path.parent().unwrap_or(Path::new(".")).join(t));
        Ok(SceneFile { path: path.to_path_buf(), width, height, triangles, texture })
    }
}
