//! The tables of `docs/MODELS.md`, made from the model list and the
//! parameter definitions (a test keeps the document equal to them).

use super::models::LightingModel;
use super::params::{Param, ParamKind, ParamValue};

/// The models table: name, aliases, group, parameters read, summary.
pub fn models_table() -> String {
    let mut t = String::from(
        "| model | also accepted | group | reads | what it shows |\n|---|---|---|---|---|\n",
    );
    for m in LightingModel::ALL {
        let d = m.descriptor();
        let aliases = if d.aliases.is_empty() {
            "–".to_string()
        } else {
            d.aliases
                .iter()
                .map(|a| format!("`{a}`"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let reads = d
            .params
            .iter()
            .map(|p| {
                let own = d.defaults.iter().find(|(q, _)| q == p);
                match own {
                    Some((_, v)) => format!("`{}` (default {v})", p.key()),
                    None => format!("`{}`", p.key()),
                }
            })
            .collect::<Vec<_>>()
            .join(", ");
        t.push_str(&format!(
            "| [{}](#{}) | {aliases} | {} | {reads} | {} |\n",
            d.title,
            d.name,
            d.group.title(),
            d.summary
        ));
    }
    t
}

/// The channels table: which of each model's terms (their formulas, per
/// light) the `ambient`, `diffuse` and `specular` channels show
/// (`docs/MODELS.md#channels`); every model's ambient lights add to the
/// `ambient` channel besides.
pub fn channels_table() -> String {
    let mut t = String::from("| model | `ambient` | `diffuse` | `specular` |\n|---|---|---|---|\n");
    let cell = |f: Option<&str>| f.map_or("–".to_string(), str::to_string);
    for m in LightingModel::ALL {
        let d = m.descriptor();
        t.push_str(&format!(
            "| [{}](#{}) | {} | {} | {} |\n",
            d.title,
            d.name,
            cell(d.formulas.ambient),
            cell(d.formulas.diffuse),
            cell(d.formulas.specular)
        ));
    }
    t
}

/// The parameters table: key, symbol, kind and range, default, meaning.
pub fn params_table() -> String {
    let mut t =
        String::from("| key | symbol | value | default | meaning |\n|---|---|---|---|---|\n");
    for p in Param::ALL {
        let s = p.spec();
        let value = match s.kind {
            ParamKind::Number => format!("number {}–{}", s.min, s.max),
            ParamKind::Integer => format!("integer {}–{}", s.min, s.max),
            ParamKind::Colour => "[r, g, b], each 0–255".to_string(),
        };
        let default = match s.default {
            ParamValue::Number(x) => x.to_string(),
            ParamValue::Integer(n) => n.to_string(),
            ParamValue::Colour([r, g, b]) => format!("[{r}, {g}, {b}]"),
        };
        // The models with a default of their own for it.
        let own: Vec<String> = LightingModel::ALL
            .iter()
            .filter_map(|m| {
                let d = m.descriptor();
                d.defaults
                    .iter()
                    .find(|(q, _)| *q == p)
                    .map(|(_, v)| format!("{}: {v}", d.title))
            })
            .collect();
        let default = if own.is_empty() {
            default
        } else {
            format!("{default} ({})", own.join(", "))
        };
        t.push_str(&format!(
            "| `{}` | {} | {value} | {default} | {} |\n",
            s.key, s.symbol, s.doc
        ));
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cells of a Markdown table row (`| a | b |` → `["a", "b"]`);
    /// a `|` inside backticks or a link is not one in these tables.
    fn cells(row: &str) -> Vec<&str> {
        let inner = row.strip_prefix('|').and_then(|r| r.strip_suffix('|'));
        inner
            .unwrap_or_else(|| panic!("not a table row: {row}"))
            .split('|')
            .map(str::trim)
            .collect()
    }

    /// `table` is a header, a separator and one row per entry of `firsts`,
    /// each row as wide as the header, its first cell holding that entry.
    fn check(table: &str, firsts: &[String]) {
        let rows: Vec<&str> = table.lines().collect();
        assert_eq!(rows.len(), 2 + firsts.len(), "{table}");
        let width = cells(rows[0]).len();
        assert!(cells(rows[1]).iter().all(|c| *c == "---"), "{}", rows[1]);
        assert_eq!(cells(rows[1]).len(), width);
        for (row, first) in rows[2..].iter().zip(firsts) {
            let c = cells(row);
            assert_eq!(c.len(), width, "{row}");
            assert_eq!(c[0], first, "{row}");
            assert!(c.iter().all(|x| !x.is_empty()), "an empty cell in {row}");
        }
    }

    #[test]
    fn each_table_has_a_full_row_per_model_or_parameter() {
        let links: Vec<String> = LightingModel::ALL
            .iter()
            .map(|m| format!("[{}](#{})", m.title(), m.name()))
            .collect();
        check(&models_table(), &links);
        check(&channels_table(), &links);
        let keys: Vec<String> = Param::ALL
            .iter()
            .map(|p| format!("`{}`", p.key()))
            .collect();
        check(&params_table(), &keys);
    }
}
