//! `cargo xtask ci`: the gate, fast checks first. CI (`.ci/run`) calls exactly this.

use std::process::Command;

/// Crates that must never appear in `apf_core`'s dependency tree.
const FORBIDDEN_IN_CORE: &[&str] = &["egui", "eframe", "wgpu", "winit", "epaint", "emath"];

fn cargo(args: &[&str]) -> Result<(), String> {
    cargo_with(args, &[])
}

/// `cargo args…` with the environment variables `env` set.
fn cargo_with(args: &[&str], env: &[(&str, &str)]) -> Result<(), String> {
    let shown: String = env.iter().map(|(k, v)| format!("{k}=\"{v}\" ")).collect();
    println!("\n==> {shown}cargo {}", args.join(" "));
    let status = Command::new(env!("CARGO"))
        .args(args)
        .envs(env.iter().copied())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "`{shown}cargo {}` failed ({status})",
            args.join(" ")
        ))
    }
}

/// The API documentation of the project's crates, with every warning (a broken or ambiguous
/// intra-doc link, a link to a private item) an error.
fn docs() -> Result<(), String> {
    cargo_with(
        &[
            "doc",
            "--no-deps",
            "-p",
            "apf_core",
            "-p",
            "apf_figure",
            "-p",
            "apf_viewer",
            "-p",
            "apf_cli",
        ],
        &[("RUSTDOCFLAGS", "-D warnings")],
    )
}

/// Fails if `apf_core` depends, directly or not, on a UI crate.
fn check_core_is_ui_free() -> Result<(), String> {
    println!("\n==> apf_core dependency tree holds no UI crate");
    for target in [None, Some("wasm32-unknown-unknown")] {
        let mut command = Command::new(env!("CARGO"));
        command.args([
            "tree",
            "-p",
            "apf_core",
            "-e",
            "normal,build",
            "--prefix",
            "none",
            "--format",
            "{p}",
        ]);
        if let Some(target) = target {
            command.args(["--target", target]);
        }
        let output = command
            .output()
            .map_err(|e| format!("cannot run cargo tree: {e}"))?;
        if !output.status.success() {
            return Err(format!(
                "cargo tree failed: {}",
                String::from_utf8_lossy(&output.stderr)
            ));
        }
        let tree = String::from_utf8_lossy(&output.stdout);
        for line in tree.lines() {
            let name = line.split_whitespace().next().unwrap_or_default();
            if FORBIDDEN_IN_CORE.contains(&name) {
                return Err(format!("apf_core depends on the UI crate `{name}`"));
            }
        }
        println!(
            "    {} crates checked ({}), none is a UI crate",
            tree.lines().count(),
            target.unwrap_or("host")
        );
    }
    Ok(())
}

/// Builds `dist/` and runs the browser test in real Chromium (web/tests, playwright-core).
fn browser_test() -> Result<(), String> {
    println!("\n==> cargo xtask web");
    let (_, gzipped) = crate::web::build()?;
    if gzipped > crate::web::MAX_GZIPPED_BYTES {
        return Err(format!(
            "the web build is {:.2} MB gzipped, over the {:.2} MB allowed (web::MAX_GZIPPED_BYTES)",
            gzipped as f64 / 1e6,
            crate::web::MAX_GZIPPED_BYTES as f64 / 1e6
        ));
    }
    let tests = crate::web::workspace_root().join("web").join("tests");
    crate::prerequisites::ensure_npm_packages(&tests)?;
    // The browser test compares the viewer's SVG export with `apf render` of the same scene.
    println!("\n==> cargo build -p apf_cli (for the figure comparison)");
    let built = Command::new(env!("CARGO"))
        .args(["build", "-p", "apf_cli"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !built.success() {
        return Err(format!("the apf build failed ({built})"));
    }
    let root = crate::web::workspace_root();
    let apf = crate::web::target_dir(&root).join("debug").join("apf");
    println!("\n==> node browser.test.mjs (web/tests)");
    let status = Command::new("node")
        .arg("browser.test.mjs")
        .env("APF_BIN", &apf)
        .current_dir(&tests)
        .status()
        .map_err(|e| format!("cannot run node: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("the browser test failed ({status})"))
    }
}

/// Runs the gate, fast checks first. `--no-browser` skips the browser test.
pub fn run(args: &[String]) -> Result<(), String> {
    let browser = !args.iter().any(|a| a == "--no-browser");
    // Fail in the first second, in one line, rather than after the build.
    crate::prerequisites::check_lavapipe()?;
    if browser {
        crate::prerequisites::check_chromium()?;
    }
    crate::prerequisites::ensure_wasm_target()?;
    cargo(&["fmt", "--all", "--", "--check"])?;
    cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    cargo(&["test", "--workspace"])?;
    docs()?;
    cargo(&[
        "build",
        "-p",
        "apf_core",
        "--target",
        "wasm32-unknown-unknown",
    ])?;
    check_core_is_ui_free()?;
    if browser {
        browser_test()?;
    }
    println!("\nxtask ci: all checks passed");
    Ok(())
}
