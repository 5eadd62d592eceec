//! Legible label text on an [`Image`]: the public-domain 8×8 bitmap font
//! (`font8x8`, ASCII), scaled by whole pixels.

use crate::picture::Image;

/// Width and height of one glyph cell at scale 1.
pub const GLYPH: u32 = 8;

/// The 8×8 bitmap of `c` (rows from the top, bit 0 the leftmost pixel);
/// ASCII, Latin-1 (°, ±, ·) and Greek (θ, ρ) are drawn, anything else as `?`.
pub fn glyph(c: char) -> [u8; 8] {
    use font8x8::legacy::{BASIC_LEGACY, GREEK_LEGACY, LATIN_LEGACY};
    let code = c as usize;
    match code {
        0..=0x7f => BASIC_LEGACY[code],
        // Latin-1: the degree sign, ±, ·, ….
        0xa0..=0xff => LATIN_LEGACY[code - 0xa0],
        // Greek: θ, ρ, α, σ, ….
        0x390..=0x3c9 => GREEK_LEGACY[code - 0x390],
        _ => BASIC_LEGACY['?' as usize],
    }
}

/// The width in pixels of `text` at `scale`.
pub fn text_width(text: &str, scale: u32) -> u32 {
    text.chars().count() as u32 * GLYPH * scale.max(1)
}

/// Draws `text` with its top-left corner at (x, y), each font pixel a
/// `scale`×`scale` square in colour `c`; returns the width drawn. Pixels
/// outside the image are skipped.
pub fn draw_text(img: &mut Image, x: i64, y: i64, text: &str, scale: u32, c: [u8; 3]) -> u32 {
    let s = scale.max(1) as i64;
    let mut cx = x;
    for ch in text.chars() {
        let g = glyph(ch);
        for (row, bits) in g.iter().enumerate() {
            for col in 0..8 {
                if bits & (1 << col) != 0 {
                    let px = cx + col * s;
                    let py = y + row as i64 * s;
                    crate::draw::fill_rect(img, px, py, s, s, c);
                }
            }
        }
        cx += 8 * s;
    }
    text_width(text, scale)
}

/// The largest scale, at most `max_scale`, at which `text` fits in `width`
/// pixels, or `None` if it does not fit even at scale 1.
pub fn fitting_scale(text: &str, width: u32, max_scale: u32) -> Option<u32> {
    (1..=max_scale.max(1))
        .rev()
        .find(|&s| text_width(text, s) <= width)
}

/// `text` in lines of at most `width` characters: broken at spaces, and
/// after a hyphen inside a word too long for a line; a piece with neither
/// that is still too long is cut into lines of `width`. Nothing is left
/// out: the lines joined by spaces (or with nothing after a hyphen) are
/// `text` with its runs of spaces made single.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    // (piece, whether a space comes before it)
    let mut pieces: Vec<(String, bool)> = Vec::new();
    for word in text.split_whitespace() {
        let mut spaced = true;
        let parts: Vec<&str> = if word.chars().count() > width {
            word.split_inclusive('-').collect()
        } else {
            vec![word]
        };
        for part in parts {
            let chars: Vec<char> = part.chars().collect();
            for chunk in chars.chunks(width) {
                pieces.push((chunk.iter().collect(), spaced));
                spaced = false;
            }
        }
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for (piece, spaced) in pieces {
        let gap = usize::from(spaced && !line.is_empty());
        if !line.is_empty() && line.chars().count() + gap + piece.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        } else if gap == 1 {
            line.push(' ');
        }
        line.push_str(&piece);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_breaks_at_spaces_then_hyphens_and_loses_nothing() {
        assert_eq!(
            wrap("Normalized Blinn-Phong", 12),
            ["Normalized", "Blinn-Phong"]
        );
        assert_eq!(wrap("Cook-Torrance", 12), ["Cook-", "Torrance"]);
        assert_eq!(
            wrap("Normalized-Blinn-Phong", 19),
            ["Normalized-Blinn-", "Phong"]
        );
        assert_eq!(wrap("Half-Lambert", 12), ["Half-Lambert"]);
        assert_eq!(
            wrap("Normalized Blinn-Phong, Gouraud", 19),
            ["Normalized", "Blinn-Phong,", "Gouraud"]
        );
        assert_eq!(wrap("Lambert, Flat", 19), ["Lambert, Flat"]);
        assert_eq!(wrap("abcdefgh", 3), ["abc", "def", "gh"]);
        assert_eq!(wrap("", 5), [""]);
    }

    #[test]
    fn letters_have_ink_and_space_has_none() {
        assert!(glyph('A').iter().any(|&b| b != 0));
        assert!(glyph(' ').iter().all(|&b| b == 0));
        assert_eq!(glyph('⊙'), glyph('?'));
    }

    #[test]
    fn text_is_drawn_at_scale() {
        let mut img = Image::new(40, 20);
        let w = draw_text(&mut img, 2, 2, "Hi", 2, [255, 255, 255]);
        assert_eq!(w, 32);
        let ink = img.data.chunks(3).filter(|p| p[0] == 255).count();
        assert!(ink > 20, "ink {ink}");
        // Nothing right of the text.
        for y in 0..20 {
            for x in 34..40 {
                assert_eq!(img.pixel(x, y), [0, 0, 0]);
            }
        }
        assert_eq!(fitting_scale("Hi", 32, 2), Some(2));
        assert_eq!(fitting_scale("Hi", 31, 2), Some(1));
        assert_eq!(fitting_scale("Hi", 15, 2), None);
    }
}
