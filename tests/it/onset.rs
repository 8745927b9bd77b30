//! The numeric onset against the closed form α̃.

use apf_core::analysis::{OnsetOptions, numeric_onset};
use apf_core::{Field, Scene};

fn onset_ratio(scene: &Scene) -> f64 {
    let field = Field::new(scene).expect("valid");
    let report = &apf_core::analysis::attractor_reports(&field)[0];
    let alpha_tilde = report.alpha_tilde.expect("α̃ exists");
    let onset = numeric_onset(
        &field,
        scene.default_region(),
        0,
        Some(alpha_tilde),
        OnsetOptions::default(),
    )
    .expect("an onset below 8 α̃");
    onset / alpha_tilde
}

#[test]
fn without_obstacles_the_onset_is_alpha_tilde() {
    for (position, gamma) in [
        ([0.64, -0.46], 17.02),
        ([0.0, 1.0], 30.0),
        ([-1.0, -0.5], 6.0),
    ] {
        let scene = Scene::from_json(&format!(
            r#"{{"goal": {{"position": [2.5, 0.0]}},
                "attractors": [{{"position": {position:?}, "gamma": {gamma}, "alpha_ratio": 0.8}}]}}"#
        ))
        .expect("valid");
        let ratio = onset_ratio(&scene);
        assert!(
            (ratio - 1.0).abs() < 1e-4,
            "attractor at {position:?}: onset/α̃ = {ratio}"
        );
    }
}

#[test]
fn an_obstacle_near_the_axis_moves_the_onset() {
    // The paper's scene: the obstacle is far enough that U_o ≈ 0 holds to better than 0.1%.
    let paper = onset_ratio(&Scene::paper_default());
    assert!((paper - 1.0).abs() < 1e-3, "paper scene: onset/α̃ = {paper}");
    // Move the obstacle next to the saddle point x̃: the assumption U_o ≈ 0 breaks and the onset
    // moves measurably away from α̃.
    let mut scene = Scene::paper_default();
    scene.obstacles[0].shape = apf_core::Shape::Disc(apf_core::DVec2::new(1.05, -0.25));
    let near = onset_ratio(&scene);
    assert!(
        (near - 1.0).abs() > 0.02,
        "obstacle near x̃: onset/α̃ = {near}"
    );
}
