//! Welding (docs/MODELS.md#normals-and-shading): one index for each
//! distinct position, so that the polygons meeting at a position share its
//! vertex and its vertex normal.
//!
//! Positions are equal when their bit patterns are, with −0 taken as +0:
//! generated grids meet at exactly equal corners, and nothing else is
//! welded.
//!
//! The welder sorts instead of looking every point up in a hash map. A
//! mesh's points are nearly all distinct, and a map of a million of them is
//! tens of megabytes, so every lookup was a cache miss or two: the map took
//! most of the time of tessellating a fine sphere. Here each point becomes
//! one 64-bit word (a hash of its position, then its index), the words are
//! sorted by hash (by radix, which reads and writes in order), and points
//! of equal position end up next to each other, in the order they came.
//! Only points whose hashes are equal are compared.

use glam::Vec3;

/// Welds `points`: the distinct positions in the order of their first
/// occurrence (each with the bits of that occurrence), and for each point
/// the index of its position among them.
pub(crate) fn weld(points: &[Vec3]) -> (Vec<Vec3>, Vec<u32>) {
    weld_with(points, hash)
}

/// [`weld`] with the given hash of a position's [`key`]: any hash gives the
/// same result, a poor one only more comparisons (the tests use a constant).
fn weld_with(points: &[Vec3], hash: impl Fn([u32; 3]) -> u32) -> (Vec<Vec3>, Vec<u32>) {
    let n = points.len();
    assert!(
        u32::try_from(n).is_ok(),
        "{n} points: more than a mesh holds"
    );
    // Each point as (hash << 32 | index): sorted, equal positions are
    // neighbours, in the order of their indices.
    let order: Vec<u64> = points
        .iter()
        .enumerate()
        .map(|(i, &p)| (u64::from(hash(key(p))) << 32) | i as u64)
        .collect();
    let order = sort_by_hash(order);
    // first[i]: the first point with point i's position.
    let mut first = vec![0u32; n];
    let mut distinct: Vec<u32> = Vec::new();
    for run in order.chunk_by(|a, b| a >> 32 == b >> 32) {
        if let [only] = run {
            first[*only as u32 as usize] = *only as u32;
            continue;
        }
        // Equal hashes: the positions seen in this run so far, each by its
        // first point.
        distinct.clear();
        for &word in run {
            let i = word as u32;
            let k = key(points[i as usize]);
            let f = match distinct.iter().find(|&&d| key(points[d as usize]) == k) {
                Some(&d) => d,
                None => {
                    distinct.push(i);
                    i
                }
            };
            first[i as usize] = f;
        }
    }
    // Number the first occurrences in order; every other point takes its
    // first's number (an earlier point, so numbered already).
    let mut positions = Vec::new();
    let mut index = first;
    for i in 0..n {
        let f = index[i] as usize;
        index[i] = if f == i {
            positions.push(points[i]);
            (positions.len() - 1) as u32
        } else {
            index[f]
        };
    }
    (positions, index)
}

/// Sorts words that are in the order of their lower halves (the points'
/// indices) by their upper halves (the hashes), keeping that order among
/// equal hashes: so sorted as numbers. A few words are sorted as such; many
/// by radix, a byte of the hash at a time, least significant first (each
/// pass is stable), which reads and writes them only in order.
fn sort_by_hash(mut words: Vec<u64>) -> Vec<u64> {
    let n = words.len();
    if n < RADIX_FROM {
        words.sort_unstable();
        return words;
    }
    let mut counts = [[0usize; 256]; 4];
    for &w in &words {
        for (d, count) in counts.iter_mut().enumerate() {
            count[digit(w, d)] += 1;
        }
    }
    let mut spare = vec![0u64; n];
    for (d, count) in counts.iter().enumerate() {
        if count.contains(&n) {
            continue; // every word has this byte: the pass would move none
        }
        let mut next = [0usize; 256];
        let mut at = 0;
        for (b, &c) in count.iter().enumerate() {
            next[b] = at;
            at += c;
        }
        for &w in &words {
            let b = digit(w, d);
            spare[next[b]] = w;
            next[b] += 1;
        }
        std::mem::swap(&mut words, &mut spare);
    }
    words
}

/// From this many points the welder sorts by radix.
const RADIX_FROM: usize = 1 << 12;

/// Byte `d` (0 the least significant) of a word's hash.
#[inline(always)]
fn digit(word: u64, d: usize) -> usize {
    ((word >> (32 + 8 * d)) & 0xff) as usize
}

/// What decides whether two positions weld: the bit patterns, −0 as +0.
#[inline]
fn key(p: Vec3) -> [u32; 3] {
    [
        (p.x + 0.0).to_bits(),
        (p.y + 0.0).to_bits(),
        (p.z + 0.0).to_bits(),
    ]
}

/// A hash of a key: MurmurHash3's 64-bit finaliser, twice. (It need not
/// resist crafted keys: the positions come from shapes and scene numbers.)
#[inline]
fn hash(k: [u32; 3]) -> u32 {
    fn mix(mut h: u64) -> u64 {
        h ^= h >> 33;
        h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^= h >> 33;
        h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
        h ^ (h >> 33)
    }
    let low = u64::from(k[0]) | (u64::from(k[1]) << 32);
    (mix(low ^ mix(u64::from(k[2]) ^ 0x9e37_79b9_7f4a_7c15)) >> 32) as u32
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;

    /// The plain welder, a map from each position to its number.
    fn by_map(points: &[Vec3]) -> (Vec<Vec3>, Vec<u32>) {
        let mut positions = Vec::new();
        let mut seen: HashMap<[u32; 3], u32> = HashMap::new();
        let index = points
            .iter()
            .map(|&p| {
                *seen.entry(key(p)).or_insert_with(|| {
                    positions.push(p);
                    (positions.len() - 1) as u32
                })
            })
            .collect();
        (positions, index)
    }

    /// Points on a coarse grid, so that many repeat; −0 among them.
    fn points(n: usize) -> Vec<Vec3> {
        let mut xorshift = crate::lanes::xorshift(0x2545_f491);
        let mut next = || (xorshift() % 7) as f32 - 3.0;
        (0..n)
            .map(|_| {
                let p = Vec3::new(next(), next(), next() * 0.5);
                if p.x == 0.0 && p.y > 0.0 {
                    Vec3::new(-0.0, p.y, p.z)
                } else {
                    p
                }
            })
            .collect()
    }

    fn same(got: &(Vec<Vec3>, Vec<u32>), want: &(Vec<Vec3>, Vec<u32>)) {
        let bits = |v: &[Vec3]| -> Vec<[u32; 3]> {
            v.iter().map(|p| p.to_array().map(f32::to_bits)).collect()
        };
        assert_eq!(bits(&got.0), bits(&want.0), "positions");
        assert_eq!(got.1, want.1, "indices");
    }

    #[test]
    fn welds_as_a_map_does() {
        for n in [0, 1, 2, 50, 1000, RADIX_FROM - 1, RADIX_FROM, 70_001] {
            let p = points(n);
            same(&weld(&p), &by_map(&p));
        }
    }

    #[test]
    fn a_hash_that_always_collides_changes_nothing() {
        for n in [3000, RADIX_FROM + 3000] {
            let p = points(n);
            same(&weld_with(&p, |_| 7), &by_map(&p));
        }
    }

    #[test]
    fn minus_zero_welds_with_zero_and_the_first_bits_stay() {
        let p = [
            Vec3::new(-0.0, 1.0, 0.0),
            Vec3::new(0.0, 1.0, -0.0),
            Vec3::ONE,
        ];
        let (positions, index) = weld(&p);
        assert_eq!(index, [0, 0, 1]);
        assert_eq!(positions[0].x.to_bits(), (-0.0f32).to_bits());
        assert_eq!(positions.len(), 2);
    }
}
