//! The tutor's own models and textures (`assets/`), built into the library with
//! `include_bytes!`, so that an installed `tutor` works once its clone is gone and the
//! WebAssembly core has its scene without a file system. A folder still wins when it has the
//! file: `$TUTOR_ASSETS`, else `assets/` in the source tree (see `lesson::assets_dir`).

use std::path::Path;

use crate::error::{Result, TutorError};
use crate::mesh::Mesh;
use crate::texture::Texture;

/// Every file of `assets/` that the tutor reads, by name.
pub const FILES: [(&str, &[u8]); 8] = [
    ("sphere.obj", include_bytes!("../assets/sphere.obj")),
    ("torus.obj", include_bytes!("../assets/torus.obj")),
    ("plane.obj", include_bytes!("../assets/plane.obj")),
    ("cube.obj", include_bytes!("../assets/cube.obj")),
    ("bricks.png", include_bytes!("../assets/bricks.png")),
    ("bricks_height.png", include_bytes!("../assets/bricks_height.png")),
    ("checker.png", include_bytes!("../assets/checker.png")),
    ("uv_grid.png", include_bytes!("../assets/uv_grid.png")),
];

/// The embedded bytes of the asset `name` ("sphere.obj").
pub fn bytes(name: &str) -> Option<&'static [u8]> {
    FILES.iter().find(|(n, _)| *n == name).map(|(_, b)| *b)
}

fn unknown(name: &str) -> TutorError {
    let names: Vec<&str> = FILES.iter().map(|(n, _)| *n).collect();
    TutorError::Invalid(format!("no asset '{name}'; the tutor's assets are {}", names.join(", ")))
}

/// The embedded model `name`.
pub fn mesh(name: &str) -> Result<Mesh> {
    Mesh::from_obj_bytes(&Path::new("assets").join(name), bytes(name).ok_or_else(|| unknown(name))?)
}

/// The embedded texture `name`.
pub fn texture(name: &str) -> Result<Texture> {
    Texture::from_bytes(&Path::new("assets").join(name), bytes(name).ok_or_else(|| unknown(name))?)
}

/// The model `name` from the folder `dir` when it holds the file, else the embedded one.
#[cfg(feature = "native")]
pub fn mesh_in(dir: &Path, name: &str) -> Result<Mesh> {
    let path = dir.join(name);
    if path.is_file() || bytes(name).is_none() {
        Mesh::load(&path)
    } else {
        mesh(name)
    }
}

/// The texture `name` from the folder `dir` when it holds the file, else the embedded one.
#[cfg(feature = "native")]
pub fn texture_in(dir: &Path, name: &str) -> Result<Texture> {
    let path = dir.join(name);
    if path.is_file() || bytes(name).is_none() {
        Texture::load(&path)
    } else {
        texture(name)
    }
}

/// The model `name` from [`crate::lesson::assets_dir`], else embedded.
#[cfg(feature = "native")]
pub fn load_mesh(name: &str) -> Result<Mesh> {
    mesh_in(&crate::lesson::assets_dir(), name)
}

/// The texture `name` from [`crate::lesson::assets_dir`], else embedded.
#[cfg(feature = "native")]
pub fn load_texture(name: &str) -> Result<Texture> {
    texture_in(&crate::lesson::assets_dir(), name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_sphere_is_the_file_in_assets() {
        let embedded = mesh("sphere.obj").unwrap();
        assert_eq!(embedded.triangles.len(), 2208);
        assert_eq!(embedded.positions.len(), 1223);
        assert!(embedded.uvs.is_some());
    }

    #[test]
    fn embedded_bricks_decode_to_512_by_512() {
        let t = texture("bricks.png").unwrap();
        assert_eq!((t.width, t.height), (512, 512));
        let h = texture("bricks_height.png").unwrap();
        assert_eq!(h.texels.len(), 512 * 512);
    }

    #[test]
    fn unknown_asset_names_the_ones_there_are() {
        let e = mesh("teapot.obj").unwrap_err().to_string();
        assert!(e.contains("teapot.obj") && e.contains("sphere.obj"), "{e}");
    }
}
