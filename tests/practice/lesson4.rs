//! Lesson 4's mistakes, each written out by hand, and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;
use tutor::shading::Light;

use super::{assert_caught, wrong};

// Lesson 4 ------------------------------------------------------------------------------

fn diffuse_no_clamp(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length_squared() * n.dot(d.normalize())
}

pub fn diffuse_over_r(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length() * n.dot(d.normalize()).max(0.0)
}

fn specular_half_not_normalized(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = d.normalize() + (eye - p).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn specular_phong(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let l = d.normalize();
    let r = 2.0 * n.dot(l) * n - l;
    ks * light.intensity / d.length_squared() * r.dot((eye - p).normalize()).max(0.0).powf(e)
}

#[test]
fn lesson4_catches_a_missing_max() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_no_clamp), ..wrong("no max") },
        "missing max(0, ·)",
    );
}

#[test]
fn lesson4_catches_r_instead_of_r_squared() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_over_r), ..wrong("I/r") },
        "divided by r instead of r²",
    );
}

#[test]
fn lesson4_catches_an_unnormalized_half_vector() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_half_not_normalized), ..wrong("l + v") },
        "not normalized",
    );
}

#[test]
fn lesson4_catches_phong_instead_of_blinn_phong() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_phong), ..wrong("phong") },
        "reflect vector",
    );
}

fn specular_view_flipped(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = (d.normalize() + (p - eye).normalize()).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

#[test]
fn lesson4_catches_the_view_vector_pointing_away_from_the_eye() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_view_flipped), ..wrong("p − eye") },
        "toward the eye",
    );
}
