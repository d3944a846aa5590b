//! The page, embedded in the binary: hand-written HTML, CSS and JS (the page's script and
//! the worker that draws the face) and the
//! vendored three.js bundle (rebuilt by `tools/studio-vendor.sh`), so the studio works
//! offline and `cargo build` needs no npm.

/// One embedded file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Asset {
    /// Its URL path.
    pub path: &'static str,
    /// Its media type.
    pub content_type: &'static str,
    /// Its bytes.
    pub bytes: &'static [u8],
}

/// Every embedded file.
pub const ASSETS: [Asset; 5] = [
    Asset {
        path: "/",
        content_type: "text/html; charset=utf-8",
        bytes: include_bytes!("web/index.html"),
    },
    Asset {
        path: "/studio.js",
        content_type: "text/javascript; charset=utf-8",
        bytes: include_bytes!("web/studio.js"),
    },
    Asset {
        path: "/face.js",
        content_type: "text/javascript; charset=utf-8",
        bytes: include_bytes!("web/face.js"),
    },
    Asset {
        path: "/studio.css",
        content_type: "text/css; charset=utf-8",
        bytes: include_bytes!("web/studio.css"),
    },
    Asset {
        path: "/vendor/three.module.js",
        content_type: "text/javascript; charset=utf-8",
        bytes: include_bytes!("web/vendor/three.module.js"),
    },
];

/// The embedded file served at `path`, if any (exact match only).
pub fn find(path: &str) -> Option<&'static Asset> {
    ASSETS.iter().find(|a| a.path == path)
}
