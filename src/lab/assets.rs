//! The page, its script and style, embedded in the binary (no network needed).

/// The page.
pub(crate) const INDEX_HTML: &str = include_str!("assets/index.html");
/// The page's script.
pub(crate) const APP_JS: &str = include_str!("assets/app.js");
/// The page's Code view (an ES module).
pub(crate) const CODE_JS: &str = include_str!("assets/code.js");
/// The page's lobe and energy view (an ES module).
pub(crate) const PLOTS_JS: &str = include_str!("assets/plots.js");
/// The page's style.
pub(crate) const STYLE_CSS: &str = include_str!("assets/style.css");
/// A small icon, so the browser's request for one is answered.
pub(crate) const FAVICON_SVG: &str = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 16 16\"><circle cx=\"8\" cy=\"8\" r=\"7\" fill=\"#bbb\"/><circle cx=\"10.5\" cy=\"5.5\" r=\"2.5\" fill=\"#fff\"/></svg>";
