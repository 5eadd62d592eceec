//! Field paths, as problems name them: `Height`, `Object[0].position`,
//! `LightSource[2].intensity[1]`.

/// Whether two field paths name the same field or one contains the other.
pub(super) fn related(a: &str, b: &str) -> bool {
    let inside = |long: &str, short: &str| {
        long.len() > short.len()
            && long.starts_with(short)
            && matches!(long.as_bytes()[short.len()], b'.' | b'[')
    };
    a == b || inside(a, b) || inside(b, a)
}

/// `path` with its last component (`.key` or `[i]`) removed.
pub(super) fn parent(path: &str) -> Option<&str> {
    let cut = path.rfind(['.', '['])?;
    Some(&path[..cut])
}

/// The path of `key` inside `prefix` (the top level when `prefix` is empty).
pub(super) fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths() {
        assert!(related("Object[0]", "Object[0].position"));
        assert!(related("Object[0].position", "Object[0].position"));
        assert!(!related("Object[1]", "Object[10].position"));
        assert_eq!(parent("Object[0].position"), Some("Object[0]"));
        assert_eq!(parent("Object[0]"), Some("Object"));
        assert_eq!(parent("Object"), None);
        assert_eq!(join("", "Height"), "Height");
        assert_eq!(join("Object[0]", "ka"), "Object[0].ka");
    }
}
