//! What the studio's end-to-end tests share: a running `mien studio` and plain HTTP/1.1
//! requests to it over a socket, sent exactly as written (no URL normalisation).

#![allow(dead_code)] // each test binary uses its own part of it

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// A `mien studio` process, stopped when dropped.
pub struct Studio {
    child: Child,
    /// The URL it printed, `http://127.0.0.1:PORT/`.
    pub url: String,
    /// `127.0.0.1:PORT`.
    pub host: String,
}

impl Studio {
    /// Starts `mien studio` with `args` and waits for its URL on standard output.
    pub fn start(args: &[&str]) -> Studio {
        let mut child = Command::new(env!("CARGO_BIN_EXE_mien"))
            .arg("studio")
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("mien studio starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().expect("its standard output"))
            .read_line(&mut line)
            .expect("mien studio prints its URL");
        let url = line.trim().to_owned();
        assert!(
            url.starts_with("http://127.0.0.1:") && url.ends_with('/'),
            "{url:?}"
        );
        let host = url
            .trim_start_matches("http://")
            .trim_end_matches('/')
            .to_owned();
        Studio { child, url, host }
    }

    /// Sends `method target` (with `body`, if any) and returns the status and body.
    pub fn request(&self, method: &str, target: &str, body: &str) -> (u16, String) {
        self.request_as(&self.host.clone(), method, target, body)
    }

    /// [`Studio::request`] with another `Host` header.
    pub fn request_as(&self, host: &str, method: &str, target: &str, body: &str) -> (u16, String) {
        let mut socket = TcpStream::connect(&self.host).expect("the studio accepts connections");
        socket
            .set_read_timeout(Some(Duration::from_secs(20)))
            .unwrap();
        write!(
            socket,
            "{method} {target} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\
             Content-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
            body.len()
        )
        .unwrap();
        let mut answer = Vec::new();
        socket.read_to_end(&mut answer).expect("an answer");
        let text = String::from_utf8_lossy(&answer).into_owned();
        let status = text
            .split(' ')
            .nth(1)
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("no status in {text:?}"));
        let body = text
            .split_once("\r\n\r\n")
            .map_or(String::new(), |(_, b)| b.to_owned());
        (status, body)
    }
}

impl Drop for Studio {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
