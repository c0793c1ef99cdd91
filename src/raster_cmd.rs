//! `tutor raster`: placeholder, being written.

use std::path::{Path, PathBuf};

/// Rasterizes a scene file into `out`.
pub fn run(scene: &Path, _out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let _ = tutor_scene(scene)?;
    Ok(Vec::new())
}

fn tutor_scene(scene: &Path) -> anyhow::Result<crate::scene_file::SceneFile> {
    Ok(crate::scene_file::SceneFile::load(scene)?)
}
