//! Positions in scene-file text: byte offsets to 1-based lines and columns
//! (columns count characters), the source line around a position, and short
//! excerpts of values as written.

use jsonc_parser::common::Range;

/// Scene-file text with the start of each of its lines.
pub(super) struct Source<'t> {
    pub(super) text: &'t str,
    line_starts: Vec<usize>,
}

impl<'t> Source<'t> {
    pub(super) fn new(text: &'t str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Source { text, line_starts }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub(super) fn loc(&self, byte: usize) -> (usize, usize) {
        let byte = byte.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= byte).max(1);
        let start = self.line_starts[line - 1];
        let col = match self.text.get(start..byte) {
            Some(s) => s.chars().count(),
            None => byte - start,
        };
        (line, col + 1)
    }

    /// The text of `r`, shortened for display (see [`shorten`]).
    pub(super) fn excerpt(&self, r: Range) -> String {
        shorten(self.text.get(r.start..r.end).unwrap_or(""), 80)
    }

    /// The source line holding byte `at`, for display: control characters
    /// (tabs) shown as spaces so columns still count characters, and a long
    /// line cut to a window around `at`, marked with `…`.
    pub(super) fn line_of(&self, at: usize) -> String {
        const BEFORE: usize = 60;
        const WIDTH: usize = 120;
        let (line, col) = self.loc(at);
        let start = self.line_starts[line - 1];
        let end = self.text[start..]
            .find('\n')
            .map_or(self.text.len(), |i| start + i);
        let chars: Vec<char> = self.text[start..end]
            .trim_end()
            .chars()
            .map(|c| if c.is_control() { ' ' } else { c })
            .collect();
        let from = (col - 1).saturating_sub(BEFORE).min(chars.len());
        let to = (from + WIDTH).min(chars.len());
        let mut out = String::new();
        if from > 0 {
            out.push('…');
        }
        out.extend(&chars[from..to]);
        if to < chars.len() {
            out.push('…');
        }
        out
    }
}

/// Shortens `s` to at most `max` characters, collapsing whitespace runs.
pub(super) fn shorten(s: &str, max: usize) -> String {
    let mut out = String::new();
    let mut n = 0;
    let mut last_space = false;
    for c in s.chars() {
        let c = if c.is_whitespace() { ' ' } else { c };
        if c == ' ' && last_space {
            continue;
        }
        last_space = c == ' ';
        if n == max {
            out.push('…');
            break;
        }
        out.push(c);
        n += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column() {
        let s = Source::new("ab\nçd\n");
        assert_eq!(s.loc(0), (1, 1));
        assert_eq!(s.loc(3), (2, 1));
        assert_eq!(s.loc(5), (2, 2));
        assert_eq!(s.loc(7), (3, 1));
    }
}
