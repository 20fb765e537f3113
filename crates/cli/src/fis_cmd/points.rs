//! The points CSV of `kangaroo fis eval`: a header naming the inputs, one point per line.

use anyhow::anyhow;
use kangaroo_control::MamdaniSpec;

/// The rows of a points CSV, each reordered into the system's input order.
pub(super) fn read(text: &str, spec: &MamdaniSpec) -> anyhow::Result<Vec<Vec<f64>>> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines
        .next()
        .ok_or_else(|| anyhow!("empty file: expected a header naming the inputs"))?;
    let columns = cells(header);
    let names: Vec<&str> = spec.inputs.iter().map(|v| v.name.as_str()).collect();
    let outputs: Vec<&str> = spec.outputs.iter().map(|v| v.name.as_str()).collect();
    // Column k feeds input slot[k]; `None` for a column naming an output (ignored).
    let mut slot: Vec<Option<usize>> = Vec::with_capacity(columns.len());
    for c in &columns {
        if outputs.contains(&c.as_str()) && !names.contains(&c.as_str()) {
            slot.push(None);
            continue;
        }
        let Some(i) = names.iter().position(|n| n == c) else {
            let near = names
                .iter()
                .min_by_key(|n| kangaroo_road::edit_distance(c, n))
                .filter(|n| kangaroo_road::edit_distance(c, n) <= 2)
                .map_or(String::new(), |n| format!(" (did you mean `{n}`?)"));
            return Err(anyhow!(
                "header column `{c}` is not an input of '{}'{near}: the header names the inputs \
                 {} (columns naming outputs are ignored)",
                spec.name,
                names.join(", ")
            ));
        };
        if slot.contains(&Some(i)) {
            return Err(anyhow!("header names input `{c}` twice"));
        }
        slot.push(Some(i));
    }
    if let Some(missing) = (0..names.len()).find(|&i| !slot.contains(&Some(i))) {
        return Err(anyhow!(
            "no column for input `{}`: the header must name every input ({})",
            names[missing],
            names.join(", ")
        ));
    }
    let mut rows = Vec::new();
    for (no, line) in lines {
        let values = cells(line);
        if values.len() != columns.len() {
            return Err(anyhow!(
                "line {}: {} values for the {} columns {}",
                no + 1,
                values.len(),
                columns.len(),
                columns.join(", ")
            ));
        }
        let mut x = vec![0.0; names.len()];
        for ((v, &i), c) in values.iter().zip(&slot).zip(&columns) {
            let Some(i) = i else { continue };
            x[i] = v
                .parse::<f64>()
                .ok()
                .filter(|x| !x.is_nan())
                .ok_or_else(|| anyhow!("line {} column `{c}`: `{v}` is not a number", no + 1))?;
        }
        rows.push(x);
    }
    Ok(rows)
}

/// The cells of one CSV line, trimmed and unquoted.
fn cells(line: &str) -> Vec<String> {
    line.split(',')
        .map(|c| c.trim().trim_matches('"').to_string())
        .collect()
}
