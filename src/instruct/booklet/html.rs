//! The booklet as one self-contained HTML file: pictures embedded as PNG
//! data, a page a step when printed.

use super::{Booklet, Picture};
use base64::Engine;
use base64::engine::general_purpose::STANDARD;
use std::fmt::Write;

const STYLE: &str = "
@page { size: A4; margin: 12mm; }
body { font-family: 'Helvetica Neue', Arial, sans-serif; color: #222; margin: 0; }
.page { break-after: page; page-break-after: always; padding: 8px 0; }
.page:last-child { break-after: auto; page-break-after: auto; }
h1 { font-size: 28pt; margin: 0 0 8px 0; }
h2 { font-size: 14pt; margin: 16px 0 6px 0; }
.head { display: flex; align-items: baseline; gap: 18px; }
.number { font-size: 40pt; font-weight: bold; }
.layer, .assembly { font-size: 13pt; color: #555; }
.note { font-size: 12pt; background: #fff3cd; border-radius: 6px; padding: 4px 10px; display: inline-block; margin: 4px 0; }
.note.tips { background: #fde2cf; }
.verdict { font-size: 13pt; border-radius: 6px; padding: 6px 12px; margin: 8px 0; }
.verdict.builds { background: #d8f0d8; }
.verdict.fails { background: #f8d7da; }
.verdict ul { margin: 4px 0 0 0; padding-left: 20px; font-size: 11pt; }
.parts { display: flex; flex-wrap: wrap; gap: 10px; align-items: flex-end; border: 2px solid #7aa7d6; border-radius: 8px; padding: 8px; background: #eef5fc; margin: 8px 0; }
.part { text-align: center; font-size: 9pt; max-width: 110px; }
.part .count { font-size: 13pt; font-weight: bold; }
.model { display: block; max-width: 100%; height: auto; margin: 8px auto; }
";

fn escape(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            '&' => "&amp;".to_string(),
            '<' => "&lt;".to_string(),
            '>' => "&gt;".to_string(),
            '"' => "&quot;".to_string(),
            c if c.is_control() => " ".to_string(),
            c => c.to_string(),
        })
        .collect()
}

fn img(picture: &Picture, class: &str, alt: &str) -> String {
    format!(
        "<img class=\"{class}\" width=\"{}\" height=\"{}\" alt=\"{}\" src=\"data:image/png;base64,{}\">",
        picture.width,
        picture.height,
        escape(alt),
        STANDARD.encode(&picture.png)
    )
}

/// The verdict box of the cover: the headline, and every reason it does
/// not build.
fn verdict(booklet: &Booklet) -> String {
    let (headline, rest) = booklet
        .verdict
        .split_first()
        .map_or(("", &[][..]), |(h, r)| (h.as_str(), r));
    let reasons: String = rest
        .iter()
        .map(|r| format!("<li>{}</li>", escape(r)))
        .collect();
    format!(
        "<div class=\"verdict {}\"><strong>{}</strong>{}</div>",
        if booklet.builds { "builds" } else { "fails" },
        escape(headline),
        if reasons.is_empty() {
            String::new()
        } else {
            format!("<ul>{reasons}</ul>")
        }
    )
}

/// The booklet as HTML.
pub fn to_html(booklet: &Booklet) -> String {
    let mut out = String::new();
    let title = escape(&booklet.title);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title} — building instructions</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
    );
    let bricks: usize = booklet.parts.iter().map(|(_, n)| n).sum();
    // "bricks" where they are all bricks; "parts" where plates are among them.
    let plates = booklet.parts.iter().any(|(p, _)| p.plate);
    let noun = if plates { "parts" } else { "bricks" };
    let _ = writeln!(
        out,
        "<section class=\"page cover\">\n<h1>{title}</h1>\n{}\n{}\n<h2>Parts: {bricks} {noun}, {} steps</h2>\n<div class=\"parts\">",
        img(
            &booklet.cover,
            "model",
            &format!("{} finished", booklet.title)
        ),
        verdict(booklet),
        booklet.pages.len()
    );
    let icon = |k: usize, count: usize| -> String {
        let (p, _) = &booklet.parts[k];
        format!(
            "<div class=\"part\">{}<div class=\"count\">{count}×</div>{} {}<br>{}</div>",
            img(&p.picture, "icon", &format!("{} {}", p.color_name, p.name)),
            escape(&p.color_name),
            escape(&p.name),
            escape(&p.part)
        )
    };
    for (k, (_, count)) in booklet.parts.iter().enumerate() {
        let _ = writeln!(out, "{}", icon(k, *count));
    }
    let _ = writeln!(out, "</div>\n</section>");
    let total = booklet.pages.len();
    for (n, page) in booklet.pages.iter().enumerate() {
        let _ = writeln!(
            out,
            "<section class=\"page step\" id=\"step-{}\">\n<div class=\"head\"><span class=\"number\">{}</span><span class=\"layer\">of {total} · {}</span><span class=\"assembly\">{}</span></div>",
            n + 1,
            n + 1,
            layers(page.layer, page.top_layer),
            escape(&booklet.assemblies[page.assembly])
        );
        for &a in &page.attaches {
            let _ = writeln!(
                out,
                "<div class=\"note\">Attach {} (built in the steps before) with these bricks.</div>",
                escape(&booklet.assemblies[a])
            );
        }
        if let Some(until) = page.hold_until {
            let _ = writeln!(
                out,
                "<div class=\"note tips\">What stands after this step would tip over on its own: hold it {}.</div>",
                match until {
                    Some(t) => format!("until step {} balances it", t + 1),
                    None => "until it is finished".to_string(),
                }
            );
        }
        if page.placed_below {
            let _ = writeln!(
                out,
                "<div class=\"note\">Nothing holds these from beneath: press them up under the bricks above.</div>"
            );
        }
        let _ = writeln!(out, "<div class=\"parts\">");
        for &(k, count) in &page.parts {
            let _ = writeln!(out, "{}", icon(k, count));
        }
        let _ = writeln!(
            out,
            "</div>\n{}\n</section>",
            img(&page.picture, "model", &format!("step {}", n + 1))
        );
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// A step's layers as the booklet names them, from 1 at the bottom:
/// "layer 3", or "layers 3–4".
fn layers(low: i32, high: i32) -> String {
    if high > low {
        format!("layers {}–{}", low + 1, high + 1)
    } else {
        format!("layer {}", low + 1)
    }
}
