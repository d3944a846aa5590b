//! Which request gets what: the embedded files, the face and the voices by id, and the
//! API, each at one exact path. Anything else, `..` and percent-encoded forms included,
//! is refused: no path from a request ever reaches the file system.

use crate::studio::assets::{self, Asset};

/// What a request asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// An embedded file.
    Asset(&'static Asset),
    /// The face's glTF.
    Face,
    /// The audio of the character's voice clip with this index.
    Voice(usize),
    /// What the page needs to build its controls.
    Info,
    /// The face at one time for the posted state.
    Frame,
    /// The timeline's curves for the posted state.
    Curves,
    /// The live channel: a WebSocket carrying states in and frames out.
    Live,
    /// Server-sent events: a `reload` when a watched file changes.
    Events,
    /// A known path asked with the wrong method.
    WrongMethod,
    /// Nothing is served there.
    NotFound,
}

/// Routes a request by its method and its request target exactly as sent.
pub fn route(method: &str, target: &str) -> Route {
    // A query string is allowed (and ignored) only where the page itself might add one.
    let path = target.split_once('?').map_or(target, |(p, _)| p);
    let get = method == "GET" || method == "HEAD";
    let post = method == "POST";
    let found = match path {
        "/api/info" => Some((Route::Info, get)),
        "/api/frame" => Some((Route::Frame, post)),
        "/api/curves" => Some((Route::Curves, post)),
        "/events" => Some((Route::Events, get)),
        "/api/live" => Some((Route::Live, get)),
        "/face" => Some((Route::Face, get)),
        _ => None,
    };
    if let Some((route, allowed)) = found {
        return if allowed { route } else { Route::WrongMethod };
    }
    if let Some(id) = path.strip_prefix("/voice/") {
        return match voice_id(id) {
            Some(i) if get => Route::Voice(i),
            Some(_) => Route::WrongMethod,
            None => Route::NotFound,
        };
    }
    match assets::find(path) {
        Some(asset) if get => Route::Asset(asset),
        Some(_) => Route::WrongMethod,
        None => Route::NotFound,
    }
}

/// A voice id: decimal digits only, no sign, no leading zero.
fn voice_id(text: &str) -> Option<usize> {
    let digits = !text.is_empty() && text.len() <= 6 && text.bytes().all(|b| b.is_ascii_digit());
    if !digits || (text.len() > 1 && text.starts_with('0')) {
        return None;
    }
    text.parse().ok()
}

/// Whether a request's `Host` header names this server as the page reaches it: with
/// a loopback address, only `127.0.0.1:PORT`, `localhost:PORT` or `[::1]:PORT` (a web
/// page elsewhere that points its own name at 127.0.0.1 is refused).
pub fn host_allowed(host: Option<&str>, port: u16, loopback: bool) -> bool {
    if !loopback {
        return true;
    }
    let Some(host) = host else {
        return false;
    };
    ["127.0.0.1", "localhost", "[::1]"]
        .iter()
        .any(|name| host.eq_ignore_ascii_case(&format!("{name}:{port}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_thing_has_one_path() {
        assert!(
            matches!(route("GET", "/"), Route::Asset(a) if a.content_type.starts_with("text/html"))
        );
        assert!(matches!(route("GET", "/studio.js"), Route::Asset(_)));
        assert!(matches!(
            route("GET", "/vendor/three.module.js"),
            Route::Asset(_)
        ));
        assert_eq!(route("GET", "/face"), Route::Face);
        assert_eq!(route("GET", "/voice/0"), Route::Voice(0));
        assert_eq!(route("GET", "/voice/12"), Route::Voice(12));
        assert_eq!(route("GET", "/api/info"), Route::Info);
        assert_eq!(route("GET", "/api/info?x=1"), Route::Info);
        assert_eq!(route("POST", "/api/frame"), Route::Frame);
        assert_eq!(route("POST", "/api/curves"), Route::Curves);
        assert_eq!(route("GET", "/events"), Route::Events);
        assert_eq!(route("GET", "/api/frame"), Route::WrongMethod);
        assert_eq!(route("DELETE", "/face"), Route::WrongMethod);
        assert_eq!(route("POST", "/"), Route::WrongMethod);
    }

    #[test]
    fn paths_that_climb_or_are_encoded_are_refused() {
        for target in [
            "/../../etc/passwd",
            "/%2e%2e/%2e%2e/etc/passwd",
            "/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd",
            "/..%2f..%2fetc%2fpasswd",
            "/studio.js/../../etc/passwd",
            "/voice/../../etc/passwd",
            "/voice/0/../../../etc/passwd",
            "/voice/%30",
            "/voice/-1",
            "/voice/+1",
            "/voice/01",
            "/voice/",
            "/voice/99999999999999999999",
            "/face/../etc/passwd",
            "/vendor/",
            "/vendor/../studio.js",
            "//etc/passwd",
            "/etc/passwd",
            "http://127.0.0.1/etc/passwd",
            "..\\..\\etc\\passwd",
            "",
            "*",
        ] {
            assert_eq!(route("GET", target), Route::NotFound, "{target}");
        }
    }

    #[test]
    fn only_this_server_s_own_names_are_hosts() {
        assert!(host_allowed(Some("127.0.0.1:8080"), 8080, true));
        assert!(host_allowed(Some("localhost:8080"), 8080, true));
        assert!(host_allowed(Some("[::1]:8080"), 8080, true));
        assert!(!host_allowed(Some("evil.example:8080"), 8080, true));
        assert!(!host_allowed(Some("127.0.0.1:9090"), 8080, true));
        assert!(!host_allowed(None, 8080, true));
        assert!(host_allowed(Some("studio.lan:8080"), 8080, false));
    }
}
