//! Collecting the problems of one scene file: each placed at the text it is
//! about, the value rules' problems placed back at the values they judge,
//! all returned together in the order of the text.

use std::collections::HashMap;

use jsonc_parser::common::Range;

use super::paths::{parent, related};
use super::source::Source;
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::scene::{validate, Scene};

/// Most problems reported for one file: the first ones in the text; the
/// last one reported says how many more were left out.
pub const MAX_PROBLEMS: usize = 100;
/// Most problems collected before sorting (bounds the memory a hostile
/// file can make the reader use).
const COLLECT_LIMIT: usize = 10 * MAX_PROBLEMS;

/// The reading of one scene file: its text and what was found in it.
pub(super) struct Ctx<'t> {
    pub(super) source: Source<'t>,
    file: Option<String>,
    pub(super) problems: Vec<Problem>,
    /// Where each field's value was written.
    pub(super) sites: HashMap<String, Range>,
    /// Fields already reported; the value rules skip them.
    pub(super) errored: Vec<String>,
    /// Problems found beyond [`COLLECT_LIMIT`], counted only.
    dropped: usize,
}

impl<'t> Ctx<'t> {
    pub(super) fn new(text: &'t str, file: Option<&str>) -> Self {
        Ctx {
            source: Source::new(text),
            file: file.map(str::to_string),
            problems: Vec::new(),
            sites: HashMap::new(),
            errored: Vec::new(),
            dropped: 0,
        }
    }

    /// The whole text.
    pub(super) fn text(&self) -> &'t str {
        self.source.text
    }

    /// 1-based line and column of a byte offset.
    pub(super) fn loc(&self, byte: usize) -> (usize, usize) {
        self.source.loc(byte)
    }

    /// The text of `r`, shortened for display.
    pub(super) fn src(&self, r: Range) -> String {
        self.source.excerpt(r)
    }

    /// Adds a problem, placed at byte `at` when given.
    pub(super) fn push(&mut self, mut p: Problem, at: Option<usize>) {
        if self.problems.len() >= COLLECT_LIMIT {
            self.dropped += 1;
            return;
        }
        if let Some(f) = &self.file {
            p = p.file(f.clone());
        }
        if let Some(b) = at {
            let (l, c) = self.loc(b);
            p = p.at(l, c);
        }
        self.problems.push(p);
    }

    /// Everything collected so far, as an error that ends the reading.
    pub(super) fn stop(&mut self) -> Error {
        Error {
            problems: std::mem::take(&mut self.problems),
        }
    }

    /// A problem about the whole text, which ends the reading.
    pub(super) fn fatal(&mut self, code: ErrorCode, rule: String) -> Error {
        self.push(Problem::new(code, rule), None);
        self.stop()
    }

    /// Reports a problem at `at` and marks `field` as reported.
    pub(super) fn report(
        &mut self,
        code: ErrorCode,
        at: Range,
        field: &str,
        value: Option<String>,
        rule: String,
    ) {
        let mut p = Problem::new(code, rule).field(field);
        if let Some(v) = value {
            p = p.value(v);
        }
        self.push(p, Some(at.start));
        self.errored.push(field.to_string());
    }

    /// Runs the value rules, places their problems in the text, and returns
    /// the scene or every problem found, in the order of the text.
    pub(super) fn finish(mut self, scene: Scene) -> Result<Scene> {
        for p in validate::problems(&scene) {
            let field = p.field.clone().unwrap_or_default();
            if self.errored.iter().any(|e| related(e, &field)) {
                continue;
            }
            let mut p = p;
            let mut path = Some(field.as_str());
            let mut exact = true;
            let mut at = None;
            while let Some(f) = path {
                if let Some(r) = self.sites.get(f) {
                    at = Some(*r);
                    break;
                }
                path = parent(f);
                exact = false;
            }
            if let (Some(r), true) = (at, exact) {
                p.value = Some(self.src(r));
            }
            self.push(p, at.map(|r| r.start));
        }
        if self.problems.is_empty() {
            return Ok(scene);
        }
        let total = self.problems.len() + self.dropped;
        let mut problems = self.problems;
        problems.sort_by_key(|p| (p.line.is_none(), p.line, p.column));
        problems.truncate(MAX_PROBLEMS);
        if total > MAX_PROBLEMS {
            if let Some(last) = problems.last_mut() {
                let more = total - MAX_PROBLEMS;
                last.rule
                    .push_str(&format!(" ({more} more problems in this file not shown)"));
            }
        }
        Err(Error { problems })
    }
}
