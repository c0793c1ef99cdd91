fn main() {
    let dir = std::path::PathBuf::from("/work/shared/games101");
    let mesh = tutor::Mesh::load(&dir.join("spot_triangulated_good.obj")).unwrap();
    let inputs = tutor::games101::Inputs { mesh: &mesh, texture: None, height_map: None };
    let frame = tutor::games101::Frame::default();
    let mut best = f64::MAX;
    for _ in 0..std::env::var("N").ok().and_then(|n| n.parse().ok()).unwrap_or(30) {
        let t = std::time::Instant::now();
        let r = tutor::games101::render(tutor::games101::Shader::Phong, inputs, &frame).unwrap();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        if best < 0.0 { println!("{:?}", r.stats); }
    }
    let r = tutor::games101::render(tutor::games101::Shader::Phong, inputs, &frame).unwrap();
    println!("{:?}\nbest phong {best:.2} ms", r.stats);
    let mut best = f64::MAX;
    for _ in 0..std::env::var("N").ok().and_then(|n| n.parse().ok()).unwrap_or(30) {
        let t = std::time::Instant::now();
        let _ = tutor::games101::render(tutor::games101::Shader::Normal, inputs, &frame).unwrap();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
    }
    println!("best normal {best:.2} ms");
}
