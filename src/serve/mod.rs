//! `shadelab serve`: the lecture's demo applet in the browser, on the reference renderer.
//!
//! In: HTTP requests on a local socket (127.0.0.1 by default): the page and its assets, and
//! the API (`docs/serve.md`): `GET /api/render?…` (PNG), `/api/pixel?x=&y=&…` (the breakdown
//! behind a pixel, with the keys of `eval --json`), `/api/scene?…` (scene TOML),
//! `/api/exercise?x=&y=&…` (exercise TOML), `/api/polar?…`, `/api/analysis?…`,
//! `/api/objects`, `/api/defaults?object=…`, `POST /api/upload` (an OBJ file).
//! Out: responses; bad parameters are HTTP 400 with a one-line JSON error naming the
//! parameter, an upload over [`UPLOAD_LIMIT`] is 413, anything but the embedded assets and
//! the API is 404.
//!
//! A front end like the CLI: requests are parsed into the library's validated configurations
//! ([`params`]) and answered by the library's functions (prepare, render, reference, probe,
//! the analyses, the scene and exercise writers); nothing here lights or shades a pixel.
//! The page (`assets/`: HTML, CSS, JavaScript, embedded at build time) only shows what the
//! API returns. Work runs on tokio's blocking pool (renders use rayon inside); a panic in a
//! request becomes HTTP 500 and the server goes on.

mod artefacts;
mod assets;
mod catalogue;
mod export;
mod frame;
mod http;
mod overlay;
mod params;
mod pixel;
mod png;
mod polar;

pub use catalogue::{MAX_UPLOADS, UPLOAD_LIMIT};
pub use params::{MAX_SIDE, PARAMETERS};

use crate::error::Error;
use std::net::{SocketAddr, TcpListener};
use std::sync::Arc;

/// An answer that is not a success: its HTTP status, the parameter at fault, one line.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    pub status: u16,
    pub parameter: Option<String>,
    pub message: String,
}

impl ApiError {
    /// HTTP 400, naming the parameter; the message is one line.
    pub fn bad_request(parameter: &str, message: impl Into<String>) -> Self {
        ApiError {
            status: 400,
            parameter: Some(parameter.to_string()),
            message: one_line(message.into()),
        }
    }

    /// HTTP 500: something the server should have been able to do.
    pub fn internal(message: impl std::fmt::Display) -> Self {
        ApiError {
            status: 500,
            parameter: None,
            message: one_line(message.to_string()),
        }
    }

    /// The JSON body: `{"error": "...", "parameter": "..."}`.
    pub fn json(&self) -> String {
        serde_json::json!({ "error": self.message, "parameter": self.parameter }).to_string()
    }
}

fn one_line(s: String) -> String {
    let line = s.lines().map(str::trim).collect::<Vec<_>>().join(" ");
    // Error messages may quote a user's input: keep them short.
    if line.chars().count() > 400 {
        line.chars().take(400).collect::<String>() + "…"
    } else {
        line
    }
}

/// What every request shares: the catalogue of objects and the prepared-scene cache.
pub struct Shared {
    catalogue: catalogue::Catalogue,
    cache: frame::Cache,
}

/// A server bound to its socket, not yet serving.
pub struct Server {
    listener: TcpListener,
    shared: Arc<Shared>,
}

impl Server {
    /// Binds `address` (port 0: any free port) and parses the embedded meshes.
    pub fn bind(address: SocketAddr) -> crate::Result<Server> {
        let listener = TcpListener::bind(address).map_err(|e| Error::Io {
            path: address.to_string(),
            message: format!("cannot listen: {e}"),
        })?;
        let shared = Arc::new(Shared {
            catalogue: catalogue::Catalogue::new()?,
            cache: frame::Cache::default(),
        });
        Ok(Server { listener, shared })
    }

    /// The address it listens on (with the port chosen when 0 was asked for).
    pub fn local_addr(&self) -> crate::Result<SocketAddr> {
        self.listener.local_addr().map_err(|e| Error::Io {
            path: "socket".into(),
            message: e.to_string(),
        })
    }

    /// Serves until the process ends.
    pub fn run(self) -> crate::Result<()> {
        let io = |e: std::io::Error| Error::Io {
            path: "server".into(),
            message: e.to_string(),
        };
        self.listener.set_nonblocking(true).map_err(io)?;
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_io()
            .build()
            .map_err(io)?;
        runtime.block_on(async move {
            let listener = tokio::net::TcpListener::from_std(self.listener).map_err(io)?;
            axum::serve(listener, http::router(self.shared)).await.map_err(io)
        })
    }

    /// Serves on a background thread; returns the address (tests and benchmarks).
    pub fn spawn(self) -> crate::Result<SocketAddr> {
        let address = self.local_addr()?;
        std::thread::Builder::new()
            .name("shadelab-serve".into())
            .spawn(move || {
                if let Err(e) = self.run() {
                    eprintln!("shadelab serve: {e}");
                }
            })
            .map_err(|e| Error::Io {
                path: "server thread".into(),
                message: e.to_string(),
            })?;
        Ok(address)
    }
}

/// Binds `127.0.0.1` on a free port and serves on a background thread: the address.
pub fn spawn_local() -> crate::Result<SocketAddr> {
    Server::bind(SocketAddr::from(([127, 0, 0, 1], 0)))?.spawn()
}
