//! `cargo xtask serve [--port 8080] [--no-build]`: builds `dist/` and serves it on 127.0.0.1
//! with a tiny std-only static server (127.0.0.1 is a secure context, which WebGPU needs).

use std::io::{BufRead as _, BufReader, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};

/// The content type of a file, by extension; `.wasm` must be `application/wasm`.
pub fn content_type(path: &Path) -> &'static str {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
    {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "json" => "application/json",
        "webmanifest" => "application/manifest+json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "css" => "text/css; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// The file under `root` that a request path names, refusing anything that climbs out.
pub fn resolve(root: &Path, request_path: &str) -> Option<PathBuf> {
    let path = request_path.split(['?', '#']).next().unwrap_or_default();
    let relative = Path::new(path.trim_start_matches('/'));
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_)))
    {
        return None;
    }
    let file = root.join(relative);
    if file.is_dir() {
        Some(file.join("index.html"))
    } else {
        Some(file)
    }
}

fn respond(mut stream: TcpStream, root: &Path) {
    let mut line = String::new();
    let mut reader = BufReader::new(match stream.try_clone() {
        Ok(s) => s,
        Err(_) => return,
    });
    if reader.read_line(&mut line).is_err() {
        return;
    }
    // Drain the headers.
    let mut header = String::new();
    while reader.read_line(&mut header).is_ok_and(|n| n > 2) {
        header.clear();
    }
    let mut parts = line.split_whitespace();
    let method = parts.next().unwrap_or_default();
    let target = parts.next().unwrap_or("/");
    let found = resolve(root, target).and_then(|p| std::fs::read(&p).ok().map(|body| (p, body)));
    let (status, kind, body) = match found {
        Some((path, body)) if method == "GET" || method == "HEAD" => {
            ("200 OK", content_type(&path), body)
        }
        _ => (
            "404 Not Found",
            "text/plain; charset=utf-8",
            b"not found\n".to_vec(),
        ),
    };
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = stream.write_all(head.as_bytes());
    if method != "HEAD" {
        let _ = stream.write_all(&body);
    }
}

/// Serves `root` on 127.0.0.1:`port` forever.
pub fn serve(root: &Path, port: u16) -> Result<(), String> {
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    println!(
        "Serving {} at http://127.0.0.1:{port}/  (Ctrl+C to stop)",
        root.display()
    );
    for stream in listener.incoming().flatten() {
        let root = root.to_path_buf();
        std::thread::spawn(move || respond(stream, &root));
    }
    Ok(())
}

/// `cargo xtask serve`.
pub fn run(args: &[String]) -> Result<(), String> {
    let mut port = 8080;
    let mut build = true;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--port" => {
                port = args
                    .next()
                    .and_then(|p| p.parse().ok())
                    .ok_or("--port needs a number")?;
            }
            "--no-build" => build = false,
            other => return Err(format!("`xtask serve`: unknown argument `{other}`")),
        }
    }
    let dist = if build {
        crate::web::build()?.0
    } else {
        crate::web::dist_dir()
    };
    serve(&dist, port)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_and_paths() {
        assert_eq!(
            content_type(Path::new("a/apf_viewer_bg.wasm")),
            "application/wasm"
        );
        let root = Path::new("/srv");
        assert_eq!(
            resolve(root, "/app.js?x=1"),
            Some(PathBuf::from("/srv/app.js"))
        );
        assert_eq!(resolve(root, "/../etc/passwd"), None);
    }
}
