//! The few SVG pieces every picture shares (grid views, deformed shape, Pareto front).

/// Escapes text for SVG element content.
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The opening `<svg>` element (sans-serif, 12 px text) and a white background, `width x height` px.
pub(crate) fn open(width: f64, height: f64) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn escapes_markup_and_opens_a_document() {
        assert_eq!(super::escape("a<b & c>"), "a&lt;b &amp; c&gt;");
        let head = super::open(900.0, 400.4);
        assert!(
            head.starts_with("<svg ")
                && head.contains("width=\"900\" height=\"400\"")
                && head.contains("fill=\"white\"")
        );
    }
}
