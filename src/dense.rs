//! Dense meshes made on demand, for measuring: a bumpy sphere of about any number of
//! triangles, with normals and uvs, and an OBJ writer for it. The speed benches and the
//! large-scene measurements use these instead of committing big files.

use std::f32::consts::{PI, TAU};
use std::io::{self, Write};

use glam::{Vec2, Vec3};

use crate::mesh::{compute_normals, Mesh};

/// A sphere of radius about 1, rippled so that its normals vary, as a grid of `rings` ×
/// `segments` quads: `2 · rings · segments` triangles, whose count is the even number nearest
/// `triangles` that this grid can make (at least 8 rings and segments).
pub fn bumpy_sphere(triangles: usize) -> Mesh {
    // Segments twice the rings, so the quads are about square: 2·r·2r = triangles.
    let rings = ((triangles as f64 / 4.0).sqrt().round() as usize).max(8);
    let segments = (triangles / (2 * rings)).max(8);
    let mut positions = Vec::with_capacity((rings + 1) * (segments + 1));
    let mut uvs = Vec::with_capacity(positions.capacity());
    for i in 0..=rings {
        let v = i as f32 / rings as f32;
        let theta = v * PI;
        for j in 0..=segments {
            let u = j as f32 / segments as f32;
            let phi = u * TAU;
            let dir = Vec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            let ripple = 1.0 + 0.04 * (7.0 * phi).sin() * (5.0 * theta).sin();
            positions.push(dir * ripple);
            uvs.push(Vec2::new(u, 1.0 - v));
        }
    }
    let row = segments as u32 + 1;
    let mut tris = Vec::with_capacity(2 * rings * segments);
    for i in 0..rings as u32 {
        for j in 0..segments as u32 {
            let (a, b) = (i * row + j, i * row + j + 1);
            let (c, d) = (a + row, b + row);
            // Counter-clockwise seen from outside.
            tris.push([a, b, d]);
            tris.push([a, d, c]);
        }
    }
    let normals = compute_normals(&positions, &tris);
    Mesh {
        path: format!("bumpy_sphere({})", tris.len()).into(),
        positions,
        normals,
        uvs: Some(uvs),
        triangles: tris,
        normals_computed: true,
    }
}

/// Writes `mesh` as OBJ: `v`, `vt` (when it has uvs), `vn`, and `f v/vt/vn` lines, every
/// number with as many digits as reading it back to the same bits needs.
pub fn write_obj(mesh: &Mesh, out: impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::with_capacity(1 << 16, out);
    writeln!(out, "# {} triangles, made by tutor::dense", mesh.triangles.len())?;
    for p in &mesh.positions {
        writeln!(out, "v {} {} {}", p.x, p.y, p.z)?;
    }
    for t in mesh.uvs.iter().flatten() {
        writeln!(out, "vt {} {}", t.x, t.y)?;
    }
    for n in &mesh.normals {
        writeln!(out, "vn {} {} {}", n.x, n.y, n.z)?;
    }
    let uvs = mesh.uvs.is_some();
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| i + 1);
        if uvs {
            writeln!(out, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")?;
        } else {
            writeln!(out, "f {a}//{a} {b}//{b} {c}//{c}")?;
        }
    }
    out.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sphere_has_about_the_triangles_asked_for_and_reads_back_the_same() {
        for n in [2_000, 20_000, 200_000] {
            let mesh = bumpy_sphere(n);
            let got = mesh.triangles.len();
            assert!(got.abs_diff(n) * 50 <= n, "{n} asked, {got} made");
        }
        let mesh = bumpy_sphere(2_000);
        let mut text = Vec::new();
        write_obj(&mesh, &mut text).unwrap();
        let back = Mesh::from_obj_bytes(std::path::Path::new("s.obj"), &text).unwrap();
        assert_eq!(back.triangles.len(), mesh.triangles.len());
        assert_eq!(back.positions.len(), mesh.positions.len());
        // The reader numbers vertices by first use: compare the corners of each triangle.
        let (back_uvs, uvs) = (back.uvs.unwrap(), mesh.uvs.unwrap());
        for (b, m) in back.triangles.iter().zip(&mesh.triangles) {
            for k in 0..3 {
                let (i, j) = (b[k] as usize, m[k] as usize);
                assert_eq!(back.positions[i], mesh.positions[j]);
                assert_eq!(back_uvs[i], uvs[j]);
            }
        }
    }
}
