//! The lanes against the one-fragment code, bit for bit.

use glam::{Vec2, Vec3, Vec4};

use super::{bumped, Vec2x4, Vec3x4};
use crate::games101::COURSE;
use crate::stages::Reference;
use crate::texture::Texture;

/// A small deterministic generator (xorshift), so that a failure names its case.
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }

    /// In [lo, hi).
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }
}

/// A `w`×`h` map of random texels.
fn map(numbers: &mut Numbers, w: u32, h: u32) -> Texture {
    let texels = (0..w * h).map(|_| Vec4::new(numbers.next(), numbers.next(), numbers.next(), 1.0)).collect();
    Texture { width: w, height: h, texels }
}

/// The one-fragment bumped normal, as the shader computes it from an interpolated normal.
fn one(map: &Texture, normal: Vec3, uv: Vec2, kh: f32, kn: f32) -> Vec3 {
    let scene = crate::games101::Scene { kh, kn, ..COURSE };
    scene.bumped(&Reference, map, normal.normalize(), uv).0
}

/// The lanes give the one-fragment bits, or `None` when a normal does not normalize to a
/// finite one (the shader's bad normal, which the one-fragment code then shades).
fn assert_lanes_match(map: &Texture, normals: [Vec3; 4], uvs: [Vec2; 4], kh: f32, kn: f32) {
    let n = Vec3x4::from_vecs(normals).normalize();
    let four = bumped(map, n, Vec2x4::from_vecs(uvs), kh, kn);
    if !normals.iter().all(|n| n.normalize().is_finite()) {
        assert!(four.is_none(), "normals {normals:?}: a bad normal is left to the one-fragment code");
        return;
    }
    let four = four.expect("finite lanes are shaded four at once");
    for (k, got) in four.to_vecs().into_iter().enumerate() {
        let want = one(map, normals[k], uvs[k], kh, kn);
        assert_eq!(
            got.to_array().map(f32::to_bits),
            want.to_array().map(f32::to_bits),
            "lane {k}: normal {:?}, uv {:?}: {got} against {want}",
            normals[k],
            uvs[k]
        );
    }
}

#[test]
fn random_lanes_are_the_one_fragment_bits() {
    let mut numbers = Numbers(0x9E37_79B9_7F4A_7C15);
    for (w, h) in [(800, 800), (1, 1), (3, 7), (64, 2)] {
        let map = map(&mut numbers, w, h);
        for _ in 0..4000 {
            let normals = [(); 4].map(|_| {
                Vec3::new(numbers.range(-2.0, 2.0), numbers.range(-2.0, 2.0), numbers.range(-2.0, 2.0))
            });
            // Inside the map and a little outside it, where the lookup clamps.
            let uvs = [(); 4].map(|_| Vec2::new(numbers.range(-0.1, 1.1), numbers.range(-0.1, 1.1)));
            assert_lanes_match(&map, normals, uvs, COURSE.kh, COURSE.kn);
        }
    }
}

#[test]
fn edge_cases_are_the_one_fragment_bits() {
    let mut numbers = Numbers(7);
    let map = map(&mut numbers, 800, 800);
    // Normals along ±y (the course's frame divides by zero there), tiny and huge ones; uvs at
    // the edges and corners, −0, and far outside.
    let normals = [
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::new(0.0, 1e-30, 0.0),
        Vec3::new(1e-20, 1.0, -1e-20),
        Vec3::new(-0.0, 3.0, 0.0),
        Vec3::new(1e30, 1e30, 1e30),
        Vec3::X,
        Vec3::new(0.3, -0.2, 0.9),
    ];
    let uvs = [
        Vec2::ZERO,
        Vec2::ONE,
        Vec2::new(-0.0, -0.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 1.0),
        Vec2::new(-5.0, 7.0),
        Vec2::new(1.0 - f32::EPSILON, 0.999_999_9),
        Vec2::new(0.5, 0.5),
    ];
    for (k, &normal) in normals.iter().enumerate() {
        for j in 0..uvs.len() {
            let four = [0, 1, 2, 3].map(|l| uvs[(j + l) % uvs.len()]);
            assert_lanes_match(
                &map,
                [normal, normals[(k + 1) % normals.len()], normal, Vec3::Z],
                four,
                0.2,
                0.1,
            );
        }
    }
    // Scales the live page's sliders can set.
    assert_lanes_match(&map, [Vec3::Z, Vec3::X, Vec3::Y, Vec3::ONE], [Vec2::splat(0.3); 4], 1.7, 0.35);
}

#[test]
fn a_lane_that_is_not_finite_is_left_to_the_one_fragment_code() {
    let map = map(&mut Numbers(3), 4, 4);
    let n = Vec3x4::from_vecs([Vec3::Z, Vec3::Z, Vec3::ZERO, Vec3::Z]).normalize();
    assert!(bumped(&map, n, Vec2x4::from_vecs([Vec2::ZERO; 4]), 0.2, 0.1).is_none(), "a zero normal");
    let n = Vec3x4::from_vecs([Vec3::Z; 4]);
    let uv = Vec2x4::from_vecs([Vec2::ZERO, Vec2::new(f32::NAN, 0.0), Vec2::ZERO, Vec2::ZERO]);
    assert!(bumped(&map, n, uv, 0.2, 0.1).is_none(), "a NaN uv");
    let empty = Texture { width: 0, height: 0, texels: Vec::new() };
    assert!(
        bumped(&empty, n, Vec2x4::from_vecs([Vec2::ZERO; 4]), 0.2, 0.1).is_none(),
        "a map without texels"
    );
}
