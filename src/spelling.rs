//! How names are matched: folded for comparison, and how far apart two
//! are, for "did you mean" (the scene file's names, the lighting models'
//! names, the CLI's and the lab's choices).

/// A name folded for comparison: lower case, without '-', '_' and spaces.
pub fn fold(name: &str) -> String {
    name.chars()
        .filter(|c| !matches!(c, '-' | '_' | ' '))
        .flat_map(char::to_lowercase)
        .collect()
}

/// Edit distance between two strings, by characters: insertions,
/// deletions, substitutions and swaps of two neighbours (`Widht` → `Width`)
/// each count one (optimal string alignment).
pub fn edit_distance(a: &str, b: &str) -> usize {
    strsim::osa_distance(a, b)
}
