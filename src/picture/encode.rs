//! PNG encoding in independent row segments, so a picture is compressed on
//! every core at once (and a band can be compressed as soon as it is drawn).
//!
//! Each segment is a run of whole rows, filtered with PNG's Sub filter
//! (which looks only at the same row, so no segment needs its neighbour)
//! and compressed on its own into raw deflate blocks with zlib-rs's fastest
//! level. Every segment but the last ends with a sync flush (byte-aligned,
//! not final); the last one ends the stream. The segments one after the
//! other, between a zlib header and the Adler-32 of all the filtered rows
//! (combined from the segments' own), are one valid zlib stream: the
//! picture's image data.

use std::cell::RefCell;

use rayon::prelude::*;
use zlib_rs::{Deflate, DeflateConfig, DeflateFlush, Method, Strategy};

use crate::error::{Error, ErrorCode, Result};

/// Rows per segment when a whole picture is encoded at once: the renderer's
/// bands, which are small enough to balance two or more cores and large
/// enough that the sync flushes cost nothing measurable.
pub const SEGMENT_ROWS: usize = 32;

/// PNG filter type 1: each byte minus the byte one pixel to its left.
const FILTER_SUB: u8 = 1;
/// Bytes per RGB pixel.
const BPP: usize = 3;

/// One segment of a picture's compressed image data.
#[derive(Debug, Clone, Default)]
pub struct Segment {
    /// Raw deflate blocks.
    deflate: Vec<u8>,
    /// Adler-32 of the filtered rows.
    adler: u32,
    /// Length of the filtered rows (a filter byte and 3·width bytes per row).
    filtered_len: u64,
}

/// A thread's buffers for the segments it compresses, kept between
/// segments: one row of RGB bytes, the same row filtered, and the
/// compressor (creating one allocates and clears a few hundred kilobytes).
#[derive(Default)]
pub struct Encoder {
    rgb: Vec<u8>,
    row: Vec<u8>,
    deflate: Option<Deflate>,
}

impl std::fmt::Debug for Encoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Encoder")
            .field("row", &self.row.len())
            .finish_non_exhaustive()
    }
}

thread_local! {
    static ENCODER: RefCell<Encoder> = RefCell::new(Encoder::default());
}

fn failed(what: impl std::fmt::Display) -> Error {
    Error::new(
        ErrorCode::NoDataToWrite,
        format!("PNG encoding failed: {what}"),
    )
}

impl Encoder {
    /// Starts writing `rows` rows of `width` RGB pixels into `segment`
    /// (reusing its buffer); `last` when they are the picture's last rows.
    /// Each row is filled through [`SegmentWriter::row`] and handed on with
    /// [`SegmentWriter::push`]: it is filtered and compressed at once,
    /// straight into the segment's spare capacity, so nothing the size of
    /// the segment is filled first (in a fresh process every such page is
    /// a page fault).
    pub fn begin<'a>(
        &'a mut self,
        segment: &'a mut Segment,
        width: u32,
        rows: usize,
        last: bool,
    ) -> Result<SegmentWriter<'a>> {
        let stride = width as usize * BPP;
        if stride == 0 || rows == 0 {
            return Err(failed(format!(
                "{rows} rows of {width} pixels are not a picture"
            )));
        }
        let deflate = self.deflate.get_or_insert_with(|| {
            Deflate::new_with_config(DeflateConfig {
                level: 1,
                method: Method::Deflated,
                // Raw deflate (negative): the zlib header and checksum
                // are written once for the whole picture.
                window_bits: -15,
                // Level 1 writes its bits straight into the pending
                // buffer, 2^(mem_level + 8) bytes, and the same bits
                // whatever its size: a small one leaves fewer fresh pages
                // to touch (zlib's default is 8).
                mem_level: 4,
                strategy: Strategy::Default,
            })
        });
        deflate.reset();
        self.rgb.resize(stride, 0);
        let filtered_len = rows * (stride + 1);
        // Room for the worst case plus the sync flush's empty stored
        // block, reserved and not filled: only what is written is touched.
        segment.deflate.clear();
        segment
            .deflate
            .reserve(zlib_rs::compress_bound(filtered_len) + 16);
        segment.adler = 1;
        segment.filtered_len = filtered_len as u64;
        Ok(SegmentWriter {
            encoder: self,
            segment,
            stride,
            left: rows,
            last,
        })
    }
}

/// A segment being written, one row at a time ([`Encoder::begin`]).
pub struct SegmentWriter<'a> {
    encoder: &'a mut Encoder,
    segment: &'a mut Segment,
    /// Bytes per row (3·width).
    stride: usize,
    /// Rows still to push.
    left: usize,
    last: bool,
}

impl SegmentWriter<'_> {
    /// The next row's RGB bytes (3·width), to be filled before
    /// [`SegmentWriter::push`].
    pub fn row(&mut self) -> &mut [u8] {
        &mut self.encoder.rgb
    }

    /// Filters and compresses the row filled through [`SegmentWriter::row`].
    pub fn push(&mut self) -> Result<()> {
        let rgb = std::mem::take(&mut self.encoder.rgb);
        let pushed = self.push_row(&rgb);
        self.encoder.rgb = rgb;
        pushed
    }

    /// Filters and compresses `rgb`, a row of 3·width bytes that is
    /// already somewhere (no copy into [`SegmentWriter::row`] first).
    pub fn push_row(&mut self, rgb: &[u8]) -> Result<()> {
        if rgb.len() != self.stride {
            return Err(failed(format!(
                "a row of {} bytes where the segment's rows have {}",
                rgb.len(),
                self.stride
            )));
        }
        if self.left == 0 {
            return Err(failed("more rows than the segment was begun with"));
        }
        self.left -= 1;
        let Encoder { row, deflate, .. } = &mut *self.encoder;
        let Some(deflate) = deflate else {
            return Err(failed("no compressor"));
        };
        filter_sub_row(rgb, row);
        let segment = &mut *self.segment;
        segment.adler = zlib_rs::adler32::adler32(segment.adler, row);
        let flush = if self.left > 0 {
            DeflateFlush::NoFlush
        } else if self.last {
            DeflateFlush::Finish
        } else {
            DeflateFlush::SyncFlush
        };
        let (taken, written) = (deflate.total_in(), deflate.total_out());
        deflate
            .compress_uninit(row, segment.deflate.spare_capacity_mut(), flush)
            .map_err(|e| failed(e.as_str()))?;
        if deflate.total_in() - taken != row.len() as u64 {
            return Err(failed("the compressor did not take every row"));
        }
        let new = (deflate.total_out() - written) as usize;
        // SAFETY: the compressor initialised the `new` bytes it wrote at
        // the start of the spare capacity (its `total_out` counts them).
        unsafe { segment.deflate.set_len(segment.deflate.len() + new) };
        Ok(())
    }

    /// Ends the segment: every row it was begun with must have been pushed.
    pub fn finish(self) -> Result<()> {
        if self.left > 0 {
            return Err(failed(format!("{} rows were never pushed", self.left)));
        }
        Ok(())
    }
}

impl Segment {
    /// Filters and compresses `rows` (whole rows of `width` RGB pixels, 3
    /// bytes each) into this segment, with this thread's [`Encoder`];
    /// `last` when they are the picture's last rows.
    pub fn encode(&mut self, rows: &[u8], width: u32, last: bool) -> Result<()> {
        let stride = width as usize * BPP;
        if stride == 0 || !rows.len().is_multiple_of(stride) {
            return Err(failed(format!(
                "{} bytes are not whole rows of {width} RGB pixels",
                rows.len()
            )));
        }
        ENCODER.with(|encoder| {
            let mut encoder = encoder.borrow_mut();
            let mut writer = encoder.begin(self, width, rows.len() / stride, last)?;
            for r in rows.chunks_exact(stride) {
                writer.push_row(r)?;
            }
            writer.finish()
        })
    }
}

/// PNG's Sub filter on one row: its filter type byte and, per byte, the
/// difference to the same channel one pixel to the left.
fn filter_sub_row(row: &[u8], out: &mut Vec<u8>) {
    // Every byte is written below: no need to clear what is kept.
    out.resize(row.len() + 1, 0);
    out[0] = FILTER_SUB;
    let o = &mut out[1..];
    let first = BPP.min(row.len());
    o[..first].copy_from_slice(&row[..first]);
    for ((d, &cur), &left) in o[first..].iter_mut().zip(&row[first..]).zip(row) {
        *d = cur.wrapping_sub(left);
    }
}

/// The PNG file of a `width`×`height` 8-bit RGB picture whose rows, top to
/// bottom, were encoded into `segments` (the last with `last` set). The
/// zlib stream is written as IDAT chunks in order (the decoder joins
/// them): its two-byte header, each segment's deflate blocks as they are,
/// and the Adler-32 of all the filtered rows, combined from the segments'
/// own; so each compressed byte is copied once, into the file.
pub fn assemble(width: u32, height: u32, segments: &[Segment]) -> Result<Vec<u8>> {
    let compressed: usize = segments.iter().map(|s| s.deflate.len()).sum();
    // Signature, IHDR and IEND, and 12 bytes around each IDAT chunk.
    let mut out = Vec::with_capacity(compressed + 12 * (segments.len() + 2) + 64);
    let mut enc = png::Encoder::new(&mut out, width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    // The image data is written as ready-made chunks, not through the
    // encoder's own compressor.
    enc.validate_sequence(false);
    let mut writer = enc.write_header().map_err(failed)?;
    // zlib header: deflate with a 32 KiB window, fastest level; the check
    // bits make 0x7801 a multiple of 31.
    writer
        .write_chunk(png::chunk::IDAT, &[0x78, 0x01])
        .map_err(failed)?;
    let mut adler = 1u32;
    for s in segments {
        writer
            .write_chunk(png::chunk::IDAT, &s.deflate)
            .map_err(failed)?;
        adler = zlib_rs::adler32::adler32_combine(adler, s.adler, s.filtered_len);
    }
    writer
        .write_chunk(png::chunk::IDAT, &adler.to_be_bytes())
        .map_err(failed)?;
    writer.finish().map_err(failed)?;
    Ok(out)
}

/// The PNG file of a `width`×`height` 8-bit RGB picture (`data`: rows from
/// the top, 3 bytes per pixel), its segments compressed in parallel.
pub fn encode_rgb(width: u32, height: u32, data: &[u8]) -> Result<Vec<u8>> {
    let stride = width as usize * BPP;
    if width == 0 || height == 0 || data.len() != stride * height as usize {
        return Err(failed(format!(
            "{} bytes are not a {width}x{height} RGB picture",
            data.len()
        )));
    }
    let chunk = stride * SEGMENT_ROWS;
    let count = data.len().div_ceil(chunk);
    let mut segments = vec![Segment::default(); count];
    segments
        .par_iter_mut()
        .zip(data.par_chunks(chunk))
        .enumerate()
        .try_for_each(|(i, (s, rows))| s.encode(rows, width, i + 1 == count))?;
    assemble(width, height, &segments)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Decodes a PNG with the png crate: (width, height, RGB bytes).
    fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
        let decoder = png::Decoder::new(bytes);
        let mut reader = decoder.read_info().expect("a PNG header");
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).expect("PNG image data");
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(info.bit_depth, png::BitDepth::Eight);
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    fn picture(width: u32, height: u32, seed: u32) -> Vec<u8> {
        let mut s = seed;
        (0..width * height * 3)
            .map(|i| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                // Smooth gradients with some noise and flat runs, like renders.
                let x = (i / 3) % width;
                if x.is_multiple_of(7) {
                    0
                } else {
                    (x as u8).wrapping_add((s % 4) as u8)
                }
            })
            .collect()
    }

    #[test]
    fn round_trips_through_the_png_decoder() {
        for (w, h) in [
            (1, 1),
            (2, 1),
            (1, 70),
            (5, 3),
            (37, 29),
            (300, 65),
            (64, 96),
        ] {
            let data = picture(w, h, w * 31 + h);
            let bytes = encode_rgb(w, h, &data).unwrap();
            assert_eq!(decode(&bytes), (w, h, data), "{w}x{h}");
        }
    }

    #[test]
    fn segments_of_any_size_join_into_one_stream() {
        // Uneven segments, single rows among them, as bands of any height give.
        let (w, h) = (23u32, 17u32);
        let data = picture(w, h, 7);
        let stride = w as usize * 3;
        let cuts = [0usize, 1, 2, 7, 8, 16, 17];
        let mut segments = Vec::new();
        for pair in cuts.windows(2) {
            let mut s = Segment::default();
            s.encode(
                &data[pair[0] * stride..pair[1] * stride],
                w,
                pair[1] == h as usize,
            )
            .unwrap();
            segments.push(s);
        }
        let bytes = assemble(w, h, &segments).unwrap();
        assert_eq!(decode(&bytes), (w, h, data));
    }

    #[test]
    fn sub_filter_matches_its_definition() {
        let (w, h) = (4usize, 2usize);
        let rows: Vec<u8> = (0..(w * h * 3) as u8).map(|v| v.wrapping_mul(37)).collect();
        let mut o = Vec::new();
        for y in 0..h {
            filter_sub_row(&rows[y * w * 3..(y + 1) * w * 3], &mut o);
            assert_eq!(o[0], FILTER_SUB);
            for i in 0..w * 3 {
                let left = if i >= 3 { rows[y * w * 3 + i - 3] } else { 0 };
                assert_eq!(o[1 + i], rows[y * w * 3 + i].wrapping_sub(left));
            }
        }
    }

    #[test]
    fn rows_pushed_one_at_a_time_make_the_picture() {
        // Two segments written through the row writer, as the renderer
        // writes its bands: the same picture as encoding the rows at once.
        let (w, h) = (19u32, 9u32);
        let data = picture(w, h, 3);
        let stride = w as usize * 3;
        let mut encoder = Encoder::default();
        let mut segments = vec![Segment::default(), Segment::default()];
        for (k, (segment, rows)) in segments.iter_mut().zip([0..5usize, 5..9]).enumerate() {
            let mut writer = encoder.begin(segment, w, rows.len(), k == 1).unwrap();
            for r in rows {
                writer
                    .row()
                    .copy_from_slice(&data[r * stride..(r + 1) * stride]);
                writer.push().unwrap();
            }
            writer.finish().unwrap();
        }
        let bytes = assemble(w, h, &segments).unwrap();
        assert_eq!(decode(&bytes), (w, h, data.clone()));
        // And the very bytes of the segments encoded whole.
        let mut whole = vec![Segment::default(), Segment::default()];
        whole[0].encode(&data[..5 * stride], w, false).unwrap();
        whole[1].encode(&data[5 * stride..], w, true).unwrap();
        assert_eq!(bytes, assemble(w, h, &whole).unwrap());
    }

    #[test]
    fn a_segment_takes_exactly_the_rows_it_was_begun_with() {
        let mut encoder = Encoder::default();
        let mut segment = Segment::default();
        let mut writer = encoder.begin(&mut segment, 4, 2, true).unwrap();
        writer.push().unwrap();
        let short = writer.finish().unwrap_err();
        assert!(
            short.to_string().contains("1 rows were never pushed"),
            "{short}"
        );
        let mut writer = encoder.begin(&mut segment, 4, 1, true).unwrap();
        writer.push().unwrap();
        let over = writer.push().unwrap_err();
        assert!(over.to_string().contains("more rows"), "{over}");
        assert!(encoder.begin(&mut segment, 0, 1, true).is_err());
        assert!(encoder.begin(&mut segment, 4, 0, true).is_err());
    }

    #[test]
    fn refuses_data_that_is_not_the_picture() {
        assert!(encode_rgb(4, 4, &[0; 47]).is_err());
        assert!(encode_rgb(0, 4, &[]).is_err());
        let mut s = Segment::default();
        assert!(s.encode(&[0; 10], 4, true).is_err());
    }
}
