//! The studio's HTTP server (tiny_http): the routes answered from the shared state, a
//! thread that reloads the state when a watched file changes, and server-sent events
//! that tell the page so.

use std::io::{Read, Write};
use std::net::SocketAddr;
use std::path::Path;
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

use mien_core::limits::MAX_BINARY_BYTES;

use crate::error::CliError;
use crate::studio::compute::Work;
use crate::studio::info::info_json;
use crate::studio::protocol::{MAX_BODY_BYTES, StateRequest};
use crate::studio::routes::{Route, host_allowed, route};
use crate::studio::session::{Content, Sources, StudioFace, Watched};

/// How often the watcher looks at the files' modification times.
const WATCH_INTERVAL: Duration = Duration::from_millis(250);
/// How long an event stream waits before it sends a keep-alive comment.
const KEEP_ALIVE: Duration = Duration::from_secs(15);
/// The threads that answer requests (event streams get their own).
const WORKERS: usize = 4;

/// What the routes read: the face, the content, and a working copy each for frames
/// and curves (so a timeline's curves do not hold up the frames of a drag).
pub struct Studio {
    sources: Sources,
    face: StudioFace,
    state: Mutex<State>,
    reloaded: Condvar,
    frames: Mutex<(u64, Work)>,
    curves: Mutex<(u64, Work)>,
}

/// The part that a reload replaces.
struct State {
    content: Arc<Content>,
    watched: Watched,
    generation: u64,
    error: Option<String>,
}

/// An answer to one request.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reply {
    /// The HTTP status.
    pub status: u16,
    /// The media type of the body.
    pub content_type: &'static str,
    /// The body.
    pub body: Vec<u8>,
}

impl Reply {
    fn ok(content_type: &'static str, body: Vec<u8>) -> Reply {
        Reply {
            status: 200,
            content_type,
            body,
        }
    }

    fn json(body: String) -> Reply {
        Reply::ok("application/json", body.into_bytes())
    }

    fn error(status: u16, message: impl Into<String>) -> Reply {
        let mut body = message.into();
        body.push('\n');
        Reply {
            status,
            content_type: "text/plain; charset=utf-8",
            body: body.into_bytes(),
        }
    }
}

impl Studio {
    /// Loads everything `sources` names; bad input is an error (exit 2).
    pub fn load(sources: Sources) -> Result<Studio, CliError> {
        let content = Content::load(&sources)?;
        let face = crate::studio::session::load_face(&sources, content.timeline.as_ref())?;
        Ok(Studio {
            sources,
            face,
            frames: Mutex::new((0, Work::new(&content))),
            curves: Mutex::new((0, Work::new(&content))),
            state: Mutex::new(State {
                watched: content.watched(),
                content: Arc::new(content),
                generation: 0,
                error: None,
            }),
            reloaded: Condvar::new(),
        })
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock leaves the state as it was: keep serving it.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Reloads the content when a watched file changed; returns whether it did.
    pub fn reload_if_changed(&self) -> bool {
        if !self.lock().watched.changed() {
            return false;
        }
        let loaded = Content::load(&self.sources);
        let mut state = self.lock();
        match loaded {
            Ok(mut content) => {
                content.keep_broken_rule_files(&state.content, &self.sources);
                state.watched = content.watched();
                state.content = Arc::new(content);
                state.error = None;
            }
            Err(e) => {
                eprintln!("mien: studio: the files did not reload: {e}");
                state.error = Some(e.to_string());
                state.watched.mark_seen();
            }
        }
        state.generation += 1;
        drop(state);
        self.reloaded.notify_all();
        true
    }

    /// The answer to `method target` with `body`, or `None` for the event stream.
    pub fn handle(&self, method: &str, target: &str, body: &[u8]) -> Option<Reply> {
        let reply = match route(method, target) {
            Route::NotFound => Reply::error(404, "not found"),
            Route::WrongMethod => Reply::error(405, "method not allowed"),
            Route::Events => return None,
            Route::Asset(asset) => Reply::ok(asset.content_type, asset.bytes.to_vec()),
            Route::Face => Reply::ok("model/gltf-binary", self.face.glb.clone()),
            Route::Voice(i) => self.voice(i),
            Route::Info => {
                let state = self.lock();
                match info_json(
                    &state.content,
                    &self.face,
                    state.generation,
                    state.error.as_deref(),
                ) {
                    Ok(json) => Reply::json(json),
                    Err(e) => Reply::error(500, e.to_string()),
                }
            }
            Route::Frame => self.compute(true, body),
            Route::Curves => self.compute(false, body),
            Route::Live => Reply::error(400, "a WebSocket upgrade is expected here"),
        };
        Some(reply)
    }

    /// The frame (or, with `frame` false, the curves) for the state in `body`: the one
    /// computation behind `POST /api/frame`, `POST /api/curves` and the live channel.
    fn compute(&self, frame: bool, body: &[u8]) -> Reply {
        let request = match StateRequest::parse(body) {
            Ok(r) => r,
            Err(e) => return Reply::error(400, e),
        };
        let (content, generation) = {
            let state = self.lock();
            (Arc::clone(&state.content), state.generation)
        };
        let slot = if frame { &self.frames } else { &self.curves };
        let mut slot = slot.lock().unwrap_or_else(|e| e.into_inner());
        if slot.0 != generation {
            *slot = (generation, Work::new(&content));
        }
        let work = &mut slot.1;
        let answer = if frame {
            work.frame_json(&content, &self.face, &request)
        } else {
            work.curves_json(&content, &request)
        };
        match answer {
            Ok(json) => Reply::json(json),
            Err(e) => Reply::error(400, e),
        }
    }

    /// The recording of voice clip `i`, read from disk as the timeline names it.
    fn voice(&self, i: usize) -> Reply {
        let audio = {
            let state = self.lock();
            let voices = state
                .content
                .timeline
                .as_ref()
                .map(|t| &t.characters[0].voices[..])
                .unwrap_or_default();
            match voices.get(i) {
                Some(v) => v.audio.clone(),
                None => return Reply::error(404, "not found"),
            }
        };
        match self
            .sources
            .access
            .read(&audio, MAX_BINARY_BYTES, "the voice's audio")
        {
            Ok(bytes) => Reply::ok(audio_type(&audio), bytes),
            Err(e) => Reply::error(404, e.to_string()),
        }
    }

    /// Waits until the generation is past `seen` or `timeout` passes; returns the generation.
    fn wait_for_reload(&self, seen: u64, timeout: Duration) -> u64 {
        let state = self.lock();
        let (state, _) = self
            .reloaded
            .wait_timeout_while(state, timeout, |s| s.generation == seen)
            .unwrap_or_else(|e| e.into_inner());
        state.generation
    }

    fn generation(&self) -> u64 {
        self.lock().generation
    }
}

/// The media type of a recording, by its extension.
fn audio_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "wav" => "audio/wav",
        "mp3" => "audio/mpeg",
        "ogg" => "audio/ogg",
        "flac" => "audio/flac",
        "m4a" | "mp4" => "audio/mp4",
        "aif" | "aiff" => "audio/aiff",
        "caf" => "audio/x-caf",
        _ => "application/octet-stream",
    }
}

/// Serves `studio` on `server` until the process ends.
pub fn serve(
    studio: Arc<Studio>,
    server: tiny_http::Server,
    addr: SocketAddr,
) -> Result<(), CliError> {
    let server = Arc::new(server);
    {
        let studio = Arc::clone(&studio);
        std::thread::spawn(move || {
            loop {
                std::thread::sleep(WATCH_INTERVAL);
                studio.reload_if_changed();
            }
        });
    }
    let loopback = addr.ip().is_loopback();
    let mut workers = Vec::new();
    for _ in 0..WORKERS {
        let server = Arc::clone(&server);
        let studio = Arc::clone(&studio);
        workers.push(std::thread::spawn(move || {
            while let Ok(request) = server.recv() {
                answer(&studio, request, addr.port(), loopback);
            }
        }));
    }
    for w in workers {
        w.join()
            .map_err(|_| CliError::internal("a studio server thread failed"))?;
    }
    Ok(())
}

/// Answers one request (an event stream on a thread of its own).
fn answer(studio: &Arc<Studio>, mut request: tiny_http::Request, port: u16, loopback: bool) {
    let host = request
        .headers()
        .iter()
        .find(|h| h.field.equiv("Host"))
        .map(|h| h.value.as_str().to_owned());
    if !host_allowed(host.as_deref(), port, loopback) {
        let _ = request.respond(to_response(Reply::error(
            403,
            "this server answers only as 127.0.0.1 or localhost",
        )));
        return;
    }
    let mut body = Vec::new();
    if request.method() == &tiny_http::Method::Post {
        let read = request
            .as_reader()
            .take(MAX_BODY_BYTES + 1)
            .read_to_end(&mut body);
        if read.is_err() || body.len() as u64 > MAX_BODY_BYTES {
            let _ = request.respond(to_response(Reply::error(
                413,
                "the request body is too large",
            )));
            return;
        }
    }
    let method = request.method().as_str().to_owned();
    let target = request.url().to_owned();
    if route(&method, &target) == Route::Live {
        let studio = Arc::clone(studio);
        std::thread::spawn(move || live(&studio, request, port));
        return;
    }
    match studio.handle(&method, &target, &body) {
        Some(reply) => {
            let _ = request.respond(to_response(reply));
        }
        None => {
            let studio = Arc::clone(studio);
            std::thread::spawn(move || events(&studio, request));
        }
    }
}

/// A reply as tiny_http's response.
fn to_response(reply: Reply) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    let header = |name: &str, value: &str| {
        tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("a valid header")
    };
    let length = reply.body.len();
    tiny_http::Response::from_data(reply.body)
        .with_chunked_threshold(length + 1)
        .with_status_code(reply.status)
        .with_header(header("Content-Type", reply.content_type))
        .with_header(header("Cache-Control", "no-store"))
        .with_header(header("X-Content-Type-Options", "nosniff"))
}

/// The live channel (`/api/live`, a WebSocket): each text message the page sends is a
/// state as `POST /api/frame` takes it, and each is answered, in order, by that frame or
/// by `{"error": "..."}`. A page of another origin is refused (a WebSocket is not held
/// to the same-origin rule), and so is a message over the size of a posted body.
fn live(studio: &Studio, request: tiny_http::Request, port: u16) {
    let header = |name: &'static str| {
        request
            .headers()
            .iter()
            .find(|h| h.field.equiv(name))
            .map(|h| h.value.as_str().to_owned())
    };
    let key = header("Sec-WebSocket-Key");
    let wants_websocket = header("Upgrade").is_some_and(|u| u.eq_ignore_ascii_case("websocket"));
    let foreign = header("Origin").is_some_and(|origin| !origin_allowed(&origin, port));
    let refusal = if !wants_websocket {
        Some((426, "a WebSocket upgrade is expected here"))
    } else if key.is_none() {
        Some((400, "the WebSocket key is missing"))
    } else if foreign {
        Some((403, "this channel answers only the studio's own page"))
    } else {
        None
    };
    if let Some((status, message)) = refusal {
        let _ = request.respond(to_response(Reply::error(status, message)));
        return;
    }
    let accept = tungstenite::handshake::derive_accept_key(key.unwrap_or_default().as_bytes());
    let response = tiny_http::Response::empty(101).with_header(
        tiny_http::Header::from_bytes(&b"Sec-WebSocket-Accept"[..], accept.as_bytes())
            .expect("a valid header"),
    );
    let stream = request.upgrade("websocket", response);
    let config = tungstenite::protocol::WebSocketConfig::default()
        .max_message_size(Some(MAX_BODY_BYTES as usize))
        .max_frame_size(Some(MAX_BODY_BYTES as usize));
    let mut socket = tungstenite::WebSocket::from_raw_socket(
        stream,
        tungstenite::protocol::Role::Server,
        Some(config),
    );
    loop {
        let body = match socket.read() {
            Ok(tungstenite::Message::Text(text)) => text.as_str().as_bytes().to_vec(),
            Ok(tungstenite::Message::Binary(bytes)) => bytes.to_vec(),
            Ok(tungstenite::Message::Close(_)) | Err(_) => return,
            // Pings are answered by the library itself.
            Ok(_) => continue,
        };
        let reply = studio.compute(true, &body);
        let text = if reply.status == 200 {
            String::from_utf8_lossy(&reply.body).into_owned()
        } else {
            let message = String::from_utf8_lossy(&reply.body);
            serde_json::json!({ "error": message.trim() }).to_string()
        };
        if socket.send(tungstenite::Message::text(text)).is_err() {
            return;
        }
    }
}

/// Whether a WebSocket's `Origin` is the studio's own page on this port.
fn origin_allowed(origin: &str, port: u16) -> bool {
    ["127.0.0.1", "localhost", "[::1]"]
        .iter()
        .any(|host| origin == format!("http://{host}:{port}"))
}

/// The event stream: `reload` with the new generation whenever the files reload.
fn events(studio: &Studio, request: tiny_http::Request) {
    let mut out = request.into_writer();
    let head = "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n\
                Connection: close\r\n\r\n";
    let mut seen = studio.generation();
    if out
        .write_all(head.as_bytes())
        .and_then(|()| write!(out, "event: hello\ndata: {seen}\n\n"))
        .and_then(|()| out.flush())
        .is_err()
    {
        return;
    }
    loop {
        let now = studio.wait_for_reload(seen, KEEP_ALIVE);
        let sent = if now == seen {
            out.write_all(b": keep-alive\n\n")
        } else {
            seen = now;
            write!(out, "event: reload\ndata: {now}\n\n")
        };
        if sent.and_then(|()| out.flush()).is_err() {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recordings_are_served_with_their_media_type() {
        for (name, kind) in [
            ("line.WAV", "audio/wav"),
            ("line.m4a", "audio/mp4"),
            ("line.aiff", "audio/aiff"),
            ("line.flac", "audio/flac"),
            ("line", "application/octet-stream"),
        ] {
            assert_eq!(audio_type(Path::new(name)), kind, "{name}");
        }
    }
}
