//! `mien studio`: a local web page to drag the emotion point, scrub a timeline, tune
//! dampening and pick rule sets while the face answers live. The page only draws; every
//! number comes from this server, computed with the code `mien eval` and `mien play` use.

mod assets;
mod compute;
mod info;
mod protocol;
mod routes;
mod server;
mod session;

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::sync::Arc;

use mien_files::FileAccess;

use crate::error::CliError;

pub use server::Studio;
pub use session::Sources;

/// Arguments of `mien studio`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Open a local web page to drag the emotion point, scrub a timeline and tune dampening, with the face live",
    long_about = "Open a local web page to drag the emotion point, scrub a timeline and tune dampening, with the face \
live.\n\nStarts a web server on this machine and prints its address; open it in a browser. The page shows the face \
(realistic or drawing style), a valence × arousal pad with an agency slider and the rule set's emotions at their \
places, sliders for a mix of emotions (Equation 1), every action's value with the rules that fired, and with a \
TIMELINE a scrub bar, play/pause with the voice, the emotion path and channel plots; dampening sliders per layer and \
region (copied as timeline RON), and a rule-set picker (the built-in sets and the rule files beside the timeline, \
reloaded when a file changes). Everything works offline; the server serves only its own page, the face and the \
timeline's voices. Stop it with Ctrl-C.",
    after_help = "Examples:\n  cargo run --release -- studio timelines/greeting.ron\n  \
mien studio                                  # the shipped head, no timeline\n  \
mien studio timelines/dampening.ron --port 8080\n  \
mien studio timelines/cutscene.ron --character Ben --face my_character.glb"
)]
pub struct StudioArgs {
    /// A timeline to scrub and play (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: Option<PathBuf>,

    /// The character of the timeline to show (default: the first).
    #[arg(long, value_name = "NAME")]
    character: Option<String>,

    /// The face (glTF .glb or .gltf, or a VRM avatar .vrm, read as `mien render` reads it); default: the
    /// character's, else the shipped head.
    #[arg(long, value_name = "FILE")]
    face: Option<PathBuf>,

    /// A rig map in RON (repeatable); replaces the shipped maps and the timeline's `map`.
    #[arg(long, value_name = "FILE")]
    map: Vec<PathBuf>,

    /// A rule set (a built-in name or a rule file) that replaces the timeline's, as in
    /// `mien play --rules`; without a timeline, the one picked first (and its folder's
    /// rule files join the picker).
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

    /// The port (default: a free one).
    #[arg(long, value_name = "N", default_value_t = 0)]
    port: u16,

    /// The address to listen on (default 127.0.0.1, this machine only).
    #[arg(long, value_name = "ADDR", default_value_t = IpAddr::V4(Ipv4Addr::LOCALHOST))]
    listen: IpAddr,
}

/// Runs `mien studio` until the process is stopped.
pub fn run(args: StudioArgs, access: &FileAccess) -> Result<(), CliError> {
    let studio = Studio::load(Sources {
        timeline: args.timeline,
        character: args.character,
        face: args.face,
        maps: args.map,
        rules: args.rules,
        access: access.clone(),
    })?;
    let wanted = SocketAddr::new(args.listen, args.port);
    let cannot = |e: &dyn std::fmt::Display| {
        CliError::input(format!(
            "--listen {} --port {}: cannot listen there: {e}",
            args.listen, args.port
        ))
    };
    let listener = listen(wanted).map_err(|e| cannot(&e))?;
    let server = tiny_http::Server::from_listener(listener, None).map_err(|e| cannot(&e))?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| CliError::internal("the server has no IP address"))?;
    let shown_host = if addr.ip().is_unspecified() {
        IpAddr::V4(Ipv4Addr::LOCALHOST)
    } else {
        addr.ip()
    };
    let url = match shown_host {
        IpAddr::V4(ip) => format!("http://{ip}:{}/", addr.port()),
        IpAddr::V6(ip) => format!("http://[{ip}]:{}/", addr.port()),
    };
    crate::write_stdout(&format!("{url}\n"))?;
    eprintln!("mien: studio: open {url} in a browser; stop with Ctrl-C");
    server::serve(Arc::new(studio), server, addr)
}

/// A listening socket whose connections send at once: `TCP_NODELAY`, which every
/// accepted connection inherits. Without it each answer's body waits for the browser's
/// delayed acknowledgement of its headers (about 40 ms on Linux), which alone held a
/// drag to under 20 updates a second.
fn listen(addr: SocketAddr) -> std::io::Result<std::net::TcpListener> {
    use socket2::{Domain, Protocol, Socket, Type};
    let socket = Socket::new(Domain::for_address(addr), Type::STREAM, Some(Protocol::TCP))?;
    // As std's `TcpListener::bind` does on Unix: a restarted studio can take its port
    // back while old connections linger in TIME_WAIT.
    #[cfg(unix)]
    socket.set_reuse_address(true)?;
    socket.set_tcp_nodelay(true)?;
    socket.bind(&addr.into())?;
    socket.listen(128)?;
    Ok(socket.into())
}
