//! `cargo xtask`: project automation (matklad's xtask pattern). Run `cargo xtask help`.
#![allow(clippy::print_stdout)]

mod ci;
mod prerequisites;
mod serve;
mod web;

use std::process::ExitCode;

const HELP: &str = "\
cargo xtask <command>

Commands:
  ci      the whole gate: fmt, clippy -D warnings, tests, the docs with -D warnings, the
          wasm32 build of apf_core, the check that apf_core's dependency tree holds no UI
          crate, then `web` and the browser test in Chromium [--no-browser skips it]
  web     the wasm build of apf_viewer (profile web), bindgen, and a self-contained dist/
  serve   `web`, then serve dist/ on 127.0.0.1 [--port 8080] [--no-build]
  help    this text
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("ci") => ci::run(&args[1..]),
        Some("web") => web::run(&args[1..]),
        Some("serve") => serve::run(&args[1..]),
        Some("help") | None => {
            print!("{HELP}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command `{other}`\n\n{HELP}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}
