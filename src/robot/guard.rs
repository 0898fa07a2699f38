//! Checks of URDF text before urdf-rs and its XML parser (RustyXML) see it.
//!
//! Two reasons. Some inputs crash them: deep nesting overflows the stack
//! (their tree walks recurse, and a stack overflow aborts the process, so
//! it cannot be caught), and an `xmlns:xmlns` declaration panics RustyXML's
//! writer. Others get messages without a place: serde's "missing field" or
//! "expected 3 found 2" name neither the element nor the link. So the text
//! is scanned here once, iteratively, into a flat list of elements, and
//! the URDF structure is checked with errors naming line, link and element.
//! What passes is still parsed by urdf-rs; only its verdict on the rest
//! (rare) keeps its own wording.

use std::collections::HashSet;
use std::ops::Range;
use std::path::Path;

use crate::error::UrdfError;

/// Deepest element nesting accepted. A URDF nests five levels (robot, link,
/// collision, geometry, box); generated files add a few. 64 is generous and
/// far below what overflows the parser's recursion on a small thread stack.
pub const MAX_DEPTH: usize = 64;

/// One element, by its start tag.
#[derive(Debug)]
pub(super) struct Element {
    pub(super) name: String,
    attrs: Vec<(String, String)>,
    pub(super) parent: Option<usize>,
    line: usize,
    /// The whole element in the text, start tag to end tag.
    pub(super) range: Range<usize>,
    /// Whether the element holds text of its own (not only elements,
    /// comments and whitespace).
    pub(super) has_text: bool,
}

/// A scanned file: its elements in document order, and what inside the
/// root element no URDF reader looks at (comments, whitespace between
/// tags), which may be cut from the text a parser is given.
pub(super) struct Scan {
    pub(super) elements: Vec<Element>,
    pub(super) trivia: Vec<Range<usize>>,
    /// Whether the file holds anything but elements, comments, whitespace,
    /// text inside elements and an XML declaration: text outside the root,
    /// CDATA, other processing instructions, a DOCTYPE. Such files are
    /// left to urdf-rs (see `reader`).
    pub(super) other_content: bool,
}

/// A problem found in the text, before it is given the file's path.
struct Issue {
    line: usize,
    element: String,
    message: String,
}

fn issue(line: usize, element: impl Into<String>, message: impl Into<String>) -> Issue {
    Issue {
        line,
        element: element.into(),
        message: message.into(),
    }
}

/// The XML-level checks (nesting depth, namespaces, tags closed): what
/// any XML parser, not just urdf-rs's, may be run on afterwards. The scan
/// is kept, so the file is read once for all the checks that follow.
pub(super) fn scan_xml(text: &str, path: &Path) -> Result<Scan, UrdfError> {
    scan(text).map_err(|i| UrdfError::Parse {
        path: path.to_path_buf(),
        message: format!("line {}: {}: {}", i.line, i.element, i.message),
    })
}

/// The URDF structure of a scanned file; elements marked in `cut` (and
/// everything inside them) are left out, as the parser will not see them.
/// Line numbers are the file's own.
pub(super) fn validate_scan(
    elements: &[Element],
    cut: &[bool],
    path: &Path,
) -> Result<(), UrdfError> {
    validate(elements, cut).map_err(|i| UrdfError::Invalid {
        path: path.to_path_buf(),
        line: i.line,
        element: i.element,
        message: i.message,
    })
}

/// Scans and checks `text`; errors name `path`.
#[cfg(test)]
fn check(text: &str, path: &Path) -> Result<(), UrdfError> {
    let scan = scan_xml(text, path)?;
    let cut = vec![false; scan.elements.len()];
    validate_scan(&scan.elements, &cut, path)
}

/// Skips to just past `end`, or returns None when it never comes.
fn skip_past(text: &str, from: usize, end: &str) -> Option<usize> {
    text[from..].find(end).map(|k| from + k + end.len())
}

fn is_name_end(c: u8) -> bool {
    c.is_ascii_whitespace() || c == b'/' || c == b'>' || c == b'='
}

/// XML's whitespace (not `is_ascii_whitespace`, which takes form feed too).
fn is_xml_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n')
}

/// The elements of `text` in document order, with nesting checked.
fn scan(text: &str) -> Result<Scan, Issue> {
    let bytes = text.as_bytes();
    let mut out: Vec<Element> = Vec::new();
    let mut trivia = Vec::new();
    let mut open: Vec<usize> = Vec::new();
    let mut i = 0;
    let mut line = 1;
    // Line numbers are counted incrementally: `line` is the line of `i`.
    let mut counted = 0;
    let mut line_at = |pos: usize, line: &mut usize| {
        *line += bytes[counted..pos].iter().filter(|&&b| b == b'\n').count();
        counted = pos;
    };
    let unterminated =
        |line: usize, what: &str| issue(line, what, "is not terminated before the end of the file");
    let mut other_content = false;
    while let Some(k) = text[i..].find('<') {
        let blank = bytes[i..i + k].iter().all(|&b| is_xml_space(b));
        if !open.is_empty() && k > 0 && blank {
            trivia.push(i..i + k);
        }
        if !blank {
            match open.last() {
                Some(&e) => out[e].has_text = true,
                None => other_content = true,
            }
        }
        i += k;
        line_at(i, &mut line);
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            let start = i;
            i = skip_past(text, i + 4, "-->").ok_or_else(|| unterminated(line, "comment"))?;
            if !open.is_empty() {
                trivia.push(start..i);
            }
        } else if rest.starts_with("<![CDATA[") {
            other_content = true;
            i = skip_past(text, i + 9, "]]>").ok_or_else(|| unterminated(line, "CDATA section"))?;
        } else if rest.starts_with("<?") {
            // Parsers part ways on processing instructions: only a plain
            // XML declaration before the root is left to the direct reader.
            let body = &rest[..rest.find("?>").unwrap_or(rest.len())];
            let declaration = body.starts_with("<?xml ") && !body[1..].contains('<');
            other_content |= !open.is_empty() || !declaration;
            i = skip_past(text, i + 2, "?>")
                .ok_or_else(|| unterminated(line, "processing instruction"))?;
        } else if rest.starts_with("<!") {
            other_content = true;
            // A DOCTYPE, possibly with an internal subset in brackets.
            let close = rest.find('>').map(|k| i + k);
            let bracket = rest.find('[').map(|k| i + k);
            i = match (bracket, close) {
                (Some(b), Some(c)) if b < c => skip_past(text, b, "]>"),
                (_, Some(c)) => Some(c + 1),
                _ => None,
            }
            .ok_or_else(|| unterminated(line, "declaration"))?;
        } else if let Some(tail) = rest.strip_prefix("</") {
            let len = tail.bytes().take_while(|&c| !is_name_end(c)).count();
            let name = &tail[..len];
            // The root's end tag ends the scan; what follows is the parser's.
            let end = skip_past(text, i + 2, ">");
            match open.pop() {
                Some(e) if open.is_empty() && out[e].name == name => {
                    out[e].range.end = end.unwrap_or(text.len());
                    break;
                }
                Some(e) if out[e].name == name => {
                    out[e].range.end = end.unwrap_or(text.len());
                }
                Some(e) => {
                    return Err(issue(
                        line,
                        format!("</{name}>"),
                        format!("closes <{}> opened at line {}", out[e].name, out[e].line),
                    ));
                }
                None => return Err(issue(line, format!("</{name}>"), "closes nothing")),
            }
            i = end.ok_or_else(|| unterminated(line, "end tag"))?;
        } else {
            let (element, end, self_closing) = start_tag(text, i, line)?;
            let index = out.len();
            let name = element.name.clone();
            out.push(Element {
                parent: open.last().copied(),
                ..element
            });
            if !self_closing {
                open.push(index);
                if open.len() > MAX_DEPTH {
                    return Err(issue(
                        line,
                        format!("<{name}>"),
                        format!("elements nest deeper than {MAX_DEPTH} levels"),
                    ));
                }
            }
            if open.is_empty() {
                // The root element is complete; the rest must be comments
                // or whitespace, which the parser checks.
                break;
            }
            i = end;
        }
    }
    if let Some(&e) = open.first() {
        line_at(text.len(), &mut line);
        return Err(issue(
            line,
            format!("<{}>", out[e].name),
            format!(
                "opened at line {} is never closed (the file ends first)",
                out[e].line
            ),
        ));
    }
    if out.is_empty() {
        return Err(issue(line, "<robot>", "the file has no XML elements"));
    }
    // After the root: whitespace only, for the direct reader.
    let after = text.get(out[0].range.end..).unwrap_or("");
    other_content |= !after.bytes().all(is_xml_space);
    Ok(Scan {
        elements: out,
        trivia,
        other_content,
    })
}

/// Parses the start tag at `i`; returns it, the index after it and whether
/// it closes itself.
fn start_tag(text: &str, i: usize, line: usize) -> Result<(Element, usize, bool), Issue> {
    let bytes = text.as_bytes();
    let mut j = i + 1;
    while j < bytes.len() && !is_name_end(bytes[j]) {
        j += 1;
    }
    let name = text[i + 1..j].to_string();
    let here = |message: String| issue(line, format!("<{name}>"), message);
    if name.is_empty() {
        return Err(here("a '<' without an element name".into()));
    }
    let mut attrs: Vec<(String, String)> = Vec::new();
    // A set, not a scan of `attrs`: a tag may carry any number of them.
    let mut seen = HashSet::new();
    loop {
        while j < bytes.len() && bytes[j].is_ascii_whitespace() {
            j += 1;
        }
        if j >= bytes.len() {
            return Err(here(
                "the tag is not terminated before the end of the file".into(),
            ));
        }
        if bytes[j] == b'>' {
            break;
        }
        if text[j..].starts_with("/>") {
            let element = Element {
                name,
                attrs,
                parent: None,
                line,
                range: i..j + 2,
                has_text: false,
            };
            return Ok((element, j + 2, true));
        }
        let start = j;
        while j < bytes.len() && !is_name_end(bytes[j]) {
            j += 1;
        }
        let attr = text[start..j].to_string();
        if attr.is_empty() {
            return Err(here(format!(
                "unexpected '{}' in the tag",
                bytes[j] as char
            )));
        }
        while j < bytes.len() && bytes[j].is_ascii_whitespace() {
            j += 1;
        }
        if j >= bytes.len() || bytes[j] != b'=' {
            return Err(here(format!("attribute '{attr}' has no value")));
        }
        j += 1;
        while j < bytes.len() && bytes[j].is_ascii_whitespace() {
            j += 1;
        }
        let quote = bytes.get(j).copied();
        if quote != Some(b'"') && quote != Some(b'\'') {
            return Err(here(format!("attribute '{attr}' value is not quoted")));
        }
        let quote = quote.unwrap_or(b'"') as char;
        let Some(len) = text[j + 1..].find(quote) else {
            return Err(here(format!("attribute '{attr}' value is never closed")));
        };
        let value = text[j + 1..j + 1 + len].to_string();
        j += len + 2;
        check_namespace(&attr, &value).map_err(here)?;
        if !seen.insert(attr.clone()) {
            return Err(here(format!("attribute '{attr}' is given twice")));
        }
        attrs.push((attr, value));
    }
    // The end is set when the end tag is found.
    let element = Element {
        name,
        attrs,
        parent: None,
        line,
        range: i..j + 1,
        has_text: false,
    };
    Ok((element, j + 1, false))
}

/// Namespace declarations RustyXML cannot write back out (it panics on
/// them): URDF has no use for either.
fn check_namespace(attr: &str, value: &str) -> Result<(), String> {
    if attr == "xmlns:xmlns" || attr.starts_with("xmlns:xmlns:") {
        return Err(format!("'{attr}' redeclares the reserved prefix 'xmlns'"));
    }
    if attr.starts_with("xmlns") && value.trim() == "http://www.w3.org/2000/xmlns/" {
        return Err(format!("'{attr}' binds the reserved xmlns namespace"));
    }
    Ok(())
}

impl Element {
    /// Every attribute as written: name and value (entities not decoded).
    pub(super) fn attrs(&self) -> impl Iterator<Item = (&str, &str)> {
        self.attrs.iter().map(|(a, v)| (a.as_str(), v.as_str()))
    }

    /// The value of attribute `name`, as written (entities not decoded).
    pub(super) fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(a, _)| a == name)
            .map(|(_, v)| v.as_str())
    }
}

/// How the parent chain of an element reads in a message, e.g.
/// "link 'shaft' collision <geometry>".
fn context(elements: &[Element], index: usize) -> String {
    let mut parts = Vec::new();
    let mut cur = Some(index);
    while let Some(i) = cur {
        let e = &elements[i];
        let named = |kind: &str| match e.attr("name") {
            Some(n) => format!("{kind} '{n}'"),
            None => format!("<{kind}>"),
        };
        match (e.name.as_str(), e.parent) {
            (_, None) => {}
            ("link" | "joint" | "material", _) => {
                parts.push(named(&e.name));
                break;
            }
            (name, _) if i == index => parts.push(format!("<{name}>")),
            (name, _) => parts.push(name.to_string()),
        }
        cur = e.parent;
    }
    if parts.is_empty() {
        return format!("<{}>", elements[index].name);
    }
    parts.reverse();
    parts.join(" ")
}

/// Child lists of the elements not in `cut`: searching the flat list per
/// element would be quadratic in the file's size.
pub(super) fn children(elements: &[Element], cut: &[bool]) -> Vec<Vec<usize>> {
    let mut kids: Vec<Vec<usize>> = vec![Vec::new(); elements.len()];
    for (i, e) in elements.iter().enumerate() {
        if let Some(p) = e.parent
            && !cut[i]
        {
            kids[p].push(i);
        }
    }
    kids
}

/// Checks the URDF structure urdf-rs relies on, element by element.
fn validate(elements: &[Element], cut: &[bool]) -> Result<(), Issue> {
    let kids = children(elements, cut);
    let root = &elements[0];
    if root.name != "robot" {
        return Err(issue(
            root.line,
            format!("<{}>", root.name),
            "the root element must be <robot>",
        ));
    }
    for (i, e) in elements.iter().enumerate() {
        if cut[i] {
            continue;
        }
        let fail = |message: String| Err(issue(e.line, context(elements, i), message));
        let parent = e.parent.map(|p| elements[p].name.as_str());
        let require = |attr: &str| -> Result<&str, Issue> {
            e.attr(attr).ok_or_else(|| {
                issue(
                    e.line,
                    context(elements, i),
                    format!("attribute '{attr}' is missing"),
                )
            })
        };
        let numbers = |attr: &str, n: usize, required: bool| -> Result<(), Issue> {
            match e.attr(attr) {
                None if required => Err(issue(
                    e.line,
                    context(elements, i),
                    format!("attribute '{attr}' is missing"),
                )),
                None => Ok(()),
                Some(v) => check_numbers(v, n)
                    .map_err(|m| issue(e.line, context(elements, i), format!("'{attr}': {m}"))),
            }
        };
        match (parent, e.name.as_str()) {
            (Some("robot"), "link" | "material") => {
                require("name")?;
            }
            (Some("robot"), "joint") => {
                require("name")?;
                let kind = require("type")?;
                const KINDS: [&str; 7] = [
                    "revolute",
                    "continuous",
                    "prismatic",
                    "fixed",
                    "floating",
                    "planar",
                    "spherical",
                ];
                if !KINDS.contains(&kind) {
                    return fail(format!(
                        "type '{kind}' is not a URDF joint type ({})",
                        KINDS.join(", ")
                    ));
                }
                for needed in ["parent", "child"] {
                    if !kids[i].iter().copied().any(|c| elements[c].name == needed) {
                        return fail(format!("<{needed} link=\"...\"/> is missing"));
                    }
                }
            }
            (Some("joint"), "parent" | "child") => {
                require("link")?;
            }
            (Some("joint"), "axis") => numbers("xyz", 3, false)?,
            (Some("joint"), "limit") => {
                for a in ["lower", "upper", "effort", "velocity"] {
                    numbers(a, 1, false)?;
                }
            }
            (Some("joint"), "mimic") => {
                require("joint")?;
                numbers("multiplier", 1, false)?;
                numbers("offset", 1, false)?;
            }
            (Some("joint" | "visual" | "collision" | "inertial"), "origin") => {
                numbers("xyz", 3, false)?;
                numbers("rpy", 3, false)?;
                numbers("quat_xyzw", 4, false)?;
            }
            (Some("visual" | "collision"), "geometry") => {
                const SHAPES: [&str; 5] = ["box", "cylinder", "sphere", "mesh", "capsule"];
                let shapes: Vec<&str> = kids[i]
                    .iter()
                    .copied()
                    .map(|c| elements[c].name.as_str())
                    .filter(|n| SHAPES.contains(n))
                    .collect();
                if shapes.len() != 1 {
                    return fail(format!(
                        "needs exactly one of <box>, <cylinder>, <sphere> or <mesh>, found {}",
                        if shapes.is_empty() {
                            "none".to_string()
                        } else {
                            shapes.join(", ")
                        }
                    ));
                }
            }
            (Some("visual" | "collision"), "material") => {}
            (Some("geometry"), "box") => numbers("size", 3, true)?,
            (Some("geometry"), "cylinder" | "capsule") => {
                numbers("radius", 1, true)?;
                numbers("length", 1, true)?;
            }
            (Some("geometry"), "sphere") => numbers("radius", 1, true)?,
            (Some("geometry"), "mesh") => {
                require("filename")?;
                numbers("scale", 3, false)?;
            }
            (Some("material"), "color") => numbers("rgba", 4, true)?,
            (Some("inertial"), "mass") => numbers("value", 1, true)?,
            (Some("visual" | "collision"), _) => {}
            _ => {}
        }
        if matches!(e.name.as_str(), "visual" | "collision")
            && parent == Some("link")
            && !kids[i]
                .iter()
                .copied()
                .any(|c| elements[c].name == "geometry")
        {
            return fail("<geometry> is missing".into());
        }
    }
    Ok(())
}

/// `n` whitespace-separated numbers, as urdf-rs reads them. Entity
/// references are left to the parser, which decodes them.
fn check_numbers(value: &str, n: usize) -> Result<(), String> {
    if value.contains('&') {
        return Ok(());
    }
    let parts: Vec<&str> = value.split_whitespace().collect();
    if let Some(bad) = parts.iter().find(|p| p.parse::<f64>().is_err()) {
        return Err(format!("'{bad}' is not a number"));
    }
    if parts.len() != n {
        return Err(format!(
            "expected {n} number{}, got {} ('{value}')",
            if n == 1 { "" } else { "s" },
            parts.len()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        match check(text, Path::new("t.urdf")) {
            Ok(()) => panic!("accepted: {text}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn deep_nesting_is_rejected_without_recursion() {
        let depth = 100_000;
        let text = format!(
            "<robot>{}{}</robot>",
            "<a>".repeat(depth),
            "</a>".repeat(depth)
        );
        let e = err(&text);
        assert!(e.contains("deeper than 64"), "{e}");
        let ok = format!(
            "<robot name=\"r\"><link name=\"l\">{}{}</link></robot>",
            "<a>".repeat(60),
            "</a>".repeat(60)
        );
        check(&ok, Path::new("t.urdf")).expect("60 levels are fine");
    }

    #[test]
    fn messages_name_the_line_link_and_element() {
        let e = err(
            "<robot name=\"r\">\n<link name=\"s\"><collision>\n<geometry></geometry></collision></link></robot>",
        );
        assert_eq!(
            e,
            "t.urdf:3: link 's' collision <geometry>: needs exactly one of <box>, <cylinder>, <sphere> or <mesh>, found none"
        );
        let e = err(
            "<robot name=\"r\"><link name=\"s\"><visual><geometry><box size=\"0.1 0.1\"/></geometry></visual></link></robot>",
        );
        assert!(
            e.contains("link 's' visual geometry <box>: 'size': expected 3 numbers, got 2"),
            "{e}"
        );
        let e = err("<robot name=\"r\">\n<link name=\"s\"/>\n");
        assert_eq!(
            e,
            "t.urdf: malformed URDF: line 3: <robot>: opened at line 1 is never closed (the file ends first)"
        );
        let e = err(
            "<robot name=\"r\"><link name=\"s\"/><joint name=\"j\" type=\"fixed\"><parent link=\"s\"/></joint></robot>",
        );
        assert!(e.contains("joint 'j'") && e.contains("<child"), "{e}");
    }

    #[test]
    fn reserved_namespace_declarations_are_rejected() {
        let e = err("<robot xmlns:xmlns=\"a\"><link name=\"a\"/></robot>");
        assert!(e.contains("xmlns:xmlns"), "{e}");
        check(
            "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><link name=\"a\"/></robot>",
            Path::new("t.urdf"),
        )
        .expect("xacro namespace declarations are common and harmless");
    }

    /// Work linear in the input: checked by sizes that a quadratic pass
    /// would not get through (no timing asserted).
    #[test]
    fn many_attributes_and_elements_stay_linear() {
        let attrs: String = (0..200_000).map(|i| format!(" a{i}=\"1\"")).collect();
        let text = format!("<robot name=\"r\"{attrs}><link name=\"l\"/></robot>");
        check(&text, Path::new("t.urdf")).expect("many attributes are fine");
        let mut text = String::from("<robot name=\"r\"><link name=\"l0\"/>");
        for i in 1..50_000 {
            text += &format!(
                "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"fixed\"><parent link=\"l0\"/><child link=\"l{i}\"/></joint>"
            );
        }
        text += "</robot>";
        check(&text, Path::new("t.urdf")).expect("many joints are fine");
    }
}
