//! `shadelab serve`: the demo applet in the browser (the library's `serve` module).
//!
//! In: `--port` (default 8080; 0 picks a free one), `--host` (default 127.0.0.1), `--open`.
//! Out: serves until interrupted; prints the address; `--open` asks the desktop to open it.

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::serve::Server;
use std::net::{IpAddr, SocketAddr};

#[derive(Args, Clone, Debug)]
pub struct ServeArgs {
    /// The port to listen on (0: any free port).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// The address to listen on: 127.0.0.1 (this machine only) unless you mean to share it.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: IpAddr,
    /// Open the page in the default browser.
    #[arg(long)]
    pub open: bool,
}

/// Asks the desktop to open `url` (xdg-open, open, or start); says so when it cannot.
fn open(url: &str) {
    let command = if cfg!(target_os = "macos") {
        ("open", vec![url])
    } else if cfg!(windows) {
        ("cmd", vec!["/C", "start", "", url])
    } else {
        ("xdg-open", vec![url])
    };
    if let Err(e) = std::process::Command::new(command.0).args(&command.1).spawn() {
        eprintln!(
            "shadelab: could not open a browser ({}: {e}): open {url} yourself",
            command.0
        );
    }
}

pub fn run(args: &ServeArgs) -> Result<Outcome, Error> {
    let server = Server::bind(SocketAddr::new(args.host, args.port))?;
    let address = server.local_addr()?;
    let url = format!("http://{address}/");
    if !args.host.is_loopback() {
        eprintln!(
            "shadelab: warning: listening on {} — anyone who can reach this machine can use the page",
            args.host
        );
    }
    println!("shadelab serve: {url}  (Ctrl-C stops it)");
    if args.open {
        open(&url);
    }
    server.run()?;
    Ok(Outcome::Success)
}
