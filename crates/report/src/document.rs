//! The report as a list of blocks, rendered to Markdown (`report.md`) and to a self-contained
//! HTML page (`report.html`).

use std::fmt::Write as _;

/// One block of the report.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A heading of level 1–3.
    Heading(u8, String),
    /// A paragraph; `code` spans in backticks.
    Para(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A table: header and rows of cells.
    Table(Vec<String>, Vec<Vec<String>>),
    /// A figure: file stem under the output directory (`fig12`), caption, and the SVG text.
    Figure(String, String, String),
    /// The findings: a boxed list right after the title, before the table of contents.
    Findings(Vec<String>),
    /// An animation: file stem under the output directory, caption, and the SVG text (no PNG).
    Animation(String, String, String),
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Escapes `s` and turns `code` spans into `<code>`.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in escape(s).split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            out.push_str(part);
        }
    }
    out
}

/// The anchor of a heading, as GitHub forms it: lower case, letters, digits, `-` and `_` kept,
/// spaces turned into `-`, everything else dropped.
pub fn slug(title: &str) -> String {
    title
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The sections and subsections (levels 2 and 3) of `blocks`, for a table of contents.
fn contents(blocks: &[Block]) -> Vec<(u8, &str)> {
    blocks
        .iter()
        .filter_map(|b| match b {
            Block::Heading(l @ 2..=3, t) => Some((*l, t.as_str())),
            _ => None,
        })
        .collect()
}

/// Whether the table of contents goes after block `i`: after the title (the first level-1
/// heading), or after the findings that follow the title, or before everything when there is
/// no title.
fn contents_after(blocks: &[Block], i: usize) -> bool {
    let Some(title) = blocks
        .iter()
        .position(|b| matches!(b, Block::Heading(1, _)))
    else {
        return false;
    };
    match blocks.get(title + 1) {
        Some(Block::Findings(_)) => i == title + 1,
        _ => i == title,
    }
}

/// Markdown, with a table of contents after the title and figures linked as `stem.svg` beside
/// the file.
pub fn markdown(blocks: &[Block]) -> String {
    let mut s = String::new();
    let toc = contents(blocks);
    for (i, b) in blocks.iter().enumerate() {
        match b {
            Block::Heading(l, t) => {
                let _ = writeln!(s, "{} {t}\n", "#".repeat(*l as usize));
            }
            Block::Para(t) => {
                let _ = writeln!(s, "{t}\n");
            }
            Block::List(items) => {
                for i in items {
                    let _ = writeln!(s, "- {i}");
                }
                s.push('\n');
            }
            Block::Table(h, rows) => {
                let cell = |c: &String| c.replace('|', "\\|");
                let _ = writeln!(
                    s,
                    "| {} |",
                    h.iter().map(cell).collect::<Vec<_>>().join(" | ")
                );
                let _ = writeln!(s, "|{}", " --- |".repeat(h.len()));
                for r in rows {
                    let _ = writeln!(
                        s,
                        "| {} |",
                        r.iter().map(cell).collect::<Vec<_>>().join(" | ")
                    );
                }
                s.push('\n');
            }
            Block::Figure(stem, caption, _) => {
                let _ = writeln!(
                    s,
                    "![{caption}]({stem}.svg)\n\n*{caption}* ([PNG]({stem}.png))\n"
                );
            }
            Block::Animation(stem, caption, _) => {
                let _ = writeln!(s, "![{caption}]({stem}.svg)\n\n*{caption}*\n");
            }
            Block::Findings(items) => {
                s.push_str("> **Findings**\n>\n");
                for i in items {
                    let _ = writeln!(s, "> - {i}");
                }
                s.push('\n');
            }
        }
        if contents_after(blocks, i) && !toc.is_empty() {
            s.push_str("Contents:\n\n");
            for (l, t) in &toc {
                let indent = "  ".repeat(usize::from(*l - 2));
                let _ = writeln!(s, "{indent}- [{t}](#{})", slug(t));
            }
            s.push('\n');
        }
    }
    s
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;\
color:#222}table{border-collapse:collapse;margin:1em 0;font-size:0.85em}td,th{border:1px solid \
#ccc;padding:3px 6px;text-align:right}th{background:#f3f3f3}td:first-child,td:nth-child(2)\
{text-align:left}figure{margin:1em 0}figure svg{max-width:100%;height:auto}code{background:\
#f3f3f3;padding:0 3px}aside.findings{border:1px solid #8aa;background:#f4f9f9;padding:0.5em \
1em;margin:1em 0}";

/// A self-contained HTML page: inline style, SVG figures inlined, no external resource.
pub fn html(title: &str, blocks: &[Block]) -> String {
    let mut s = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>{STYLE}</style>\n</head>\n<body>\n",
        escape(title)
    );
    let toc = contents(blocks);
    for (i, b) in blocks.iter().enumerate() {
        match b {
            Block::Heading(l, t) => {
                let _ = writeln!(s, "<h{l} id=\"{}\">{}</h{l}>", slug(t), inline(t));
            }
            Block::Para(t) => {
                let _ = writeln!(s, "<p>{}</p>", inline(t));
            }
            Block::List(items) => {
                s.push_str("<ul>\n");
                for i in items {
                    let _ = writeln!(s, "<li>{}</li>", inline(i));
                }
                s.push_str("</ul>\n");
            }
            Block::Table(h, rows) => {
                s.push_str("<table>\n<tr>");
                for c in h {
                    let _ = write!(s, "<th>{}</th>", inline(c));
                }
                s.push_str("</tr>\n");
                for r in rows {
                    s.push_str("<tr>");
                    for c in r {
                        let _ = write!(s, "<td>{}</td>", inline(c));
                    }
                    s.push_str("</tr>\n");
                }
                s.push_str("</table>\n");
            }
            Block::Figure(_, caption, svg) | Block::Animation(_, caption, svg) => {
                let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
                let _ = writeln!(
                    s,
                    "<figure>\n{body}\n<figcaption>{}</figcaption>\n</figure>",
                    inline(caption)
                );
            }
            Block::Findings(items) => {
                s.push_str("<aside class=\"findings\">\n<p><strong>Findings</strong></p>\n<ul>\n");
                for i in items {
                    let _ = writeln!(s, "<li>{}</li>", inline(i));
                }
                s.push_str("</ul>\n</aside>\n");
            }
        }
        if contents_after(blocks, i) && !toc.is_empty() {
            s.push_str("<nav>\n<p>Contents:</p>\n<ul>\n");
            for (l, t) in &toc {
                let style = if *l == 3 {
                    " style=\"margin-left:1.5em\""
                } else {
                    ""
                };
                let _ = writeln!(
                    s,
                    "<li{style}><a href=\"#{}\">{}</a></li>",
                    slug(t),
                    inline(t)
                );
            }
            s.push_str("</ul>\n</nav>\n");
        }
    }
    s.push_str("</body>\n</html>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_findings_come_after_the_title_and_before_the_contents() {
        let blocks = vec![
            Block::Heading(1, "Report".into()),
            Block::Findings(vec!["lqr is best".into()]),
            Block::Para("intro".into()),
            Block::Heading(2, "Table 6".into()),
        ];
        let md = markdown(&blocks);
        let (f, c, i) = (
            md.find("> **Findings**").unwrap(),
            md.find("Contents:").unwrap(),
            md.find("intro").unwrap(),
        );
        assert!(f < c && c < i, "{md}");
        assert!(md.contains("> - lqr is best"), "{md}");
        let page = html("r", &blocks);
        let (f, c) = (
            page.find("<aside class=\"findings\">").unwrap(),
            page.find("<nav>").unwrap(),
        );
        assert!(f < c, "{page}");
    }

    #[test]
    fn the_contents_link_every_section_by_its_anchor() {
        let blocks = vec![
            Block::Heading(1, "Report".into()),
            Block::Para("intro".into()),
            Block::Heading(2, "Table 6: roads".into()),
            Block::Heading(3, "Fig. 12 (a–j)".into()),
        ];
        assert_eq!(slug("Table 6: roads"), "table-6-roads");
        let md = markdown(&blocks);
        assert!(md.contains("- [Table 6: roads](#table-6-roads)"), "{md}");
        assert!(md.contains("  - [Fig. 12 (a–j)](#fig-12-aj)"), "{md}");
        assert!(md.find("Contents").unwrap() < md.find("intro").unwrap());
        let page = html("r", &blocks);
        assert!(page.contains("<h2 id=\"table-6-roads\">"), "{page}");
        assert!(page.contains("<a href=\"#table-6-roads\">"), "{page}");
    }
}
