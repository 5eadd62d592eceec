//! The page's files, embedded in the binary (no network needed): the
//! second route table of [`super::routes`], one route per file served.

use super::routes::{Answer, Method, Route};

/// The content type of the page's scripts (classic scripts and ES modules
/// alike: a module must be served with a JavaScript MIME type).
pub(crate) const JS: &str = "text/javascript; charset=utf-8";

/// The page's HTML.
const INDEX_HTML: &str = include_str!("assets/index.html");

/// A small icon, so the browser's request for one is answered.
const FAVICON_SVG: &str = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 16 16\"><circle cx=\"8\" cy=\"8\" r=\"7\" fill=\"#bbb\"/><circle cx=\"10.5\" cy=\"5.5\" r=\"2.5\" fill=\"#fff\"/></svg>";

/// A route answering `GET path` with `body`.
const fn file(path: &'static str, content_type: &'static str, body: &'static str) -> Route {
    Route {
        method: Method::Get,
        path,
        answer: Answer::File { content_type, body },
    }
}

/// A route answering `GET /name` with the script `assets/name`.
macro_rules! script {
    ($name:literal) => {
        file(
            concat!("/", $name),
            JS,
            include_str!(concat!("assets/", $name)),
        )
    };
}

/// Every file of the page.
pub(crate) const ASSETS: &[Route] = &[
    file("/", "text/html; charset=utf-8", INDEX_HTML),
    file("/index.html", "text/html; charset=utf-8", INDEX_HTML),
    file(
        "/style.css",
        "text/css; charset=utf-8",
        include_str!("assets/style.css"),
    ),
    file("/favicon.ico", "image/svg+xml", FAVICON_SVG),
    // The page's ES modules: app.js and every module it imports.
    script!("app.js"),
    script!("camera.js"),
    script!("catalogue.js"),
    script!("code.js"),
    script!("controls.js"),
    script!("dom.js"),
    script!("explain.js"),
    script!("files.js"),
    script!("gizmos.js"),
    script!("keyboard.js"),
    script!("messages.js"),
    script!("numbers.js"),
    script!("overlay.js"),
    script!("panel.js"),
    script!("plots.js"),
    script!("render.js"),
    script!("scene.js"),
    script!("scenefile.js"),
    script!("state.js"),
];
