//! The few XML-writing helpers the packaging, SSP and OSP writers share
//! (`quick-xml`'s writer underneath).

use quick_xml::events::{BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

pub type XmlResult<T> = Result<T, quick_xml::Error>;

/// A start tag with its attributes.
pub fn element<'a>(name: &'a str, attrs: &[(&'a str, &'a str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

/// `<name attrs>text</name>`.
pub fn text_element(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    attrs: &[(&str, &str)],
    text: &str,
) -> XmlResult<()> {
    w.write_event(Event::Start(element(name, attrs)))?;
    w.write_event(Event::Text(BytesText::new(text)))?;
    w.write_event(Event::End(BytesEnd::new(name)))?;
    Ok(())
}

/// The document, ending with a newline.
pub fn finish(w: Writer<Vec<u8>>) -> String {
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    text
}

pub fn io_error(e: quick_xml::Error) -> std::io::Error {
    std::io::Error::other(e.to_string())
}
