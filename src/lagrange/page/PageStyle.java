package lagrange.page;

/**
 * The page's style sheet, written into the page so that it needs no other file: one column no
 * wider than a snapshot and its margins, pictures never wider than their natural width nor the
 * screen, the system's own fonts (none from the network), and a print style for the lecture's
 * printouts: black on white, no picture split across two sheets.
 */
final class PageStyle {

    static final String CSS = """
            html { -webkit-text-size-adjust: 100%; text-size-adjust: 100%; }
            body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
                   line-height: 1.5; color: #1a1a1a; background: #fff;
                   max-width: 40rem; margin: 0 auto; padding: 1rem; }
            header { overflow: hidden; border-bottom: 1px solid #ccc; margin-bottom: 1rem; }
            h1 { font-size: 1.6rem; line-height: 1.25; margin: 0 0 .5rem; }
            h2 { font-size: 1.3rem; margin: 2rem 0 .5rem; }
            h3, h4, h5 { font-size: 1.05rem; margin: 1.25rem 0 .25rem; }
            .face { float: right; margin: 0 0 .75rem 1rem; max-width: 30%; max-height: 12rem;
                    width: auto; height: auto; border: 1px solid #ccc; }
            .name { font-size: 1.2rem; font-weight: 600; margin: 0; }
            .email, .problem { margin: .25rem 0 .75rem; }
            .problem { color: #a00000; }
            img { max-width: 100%; height: auto; }
            figure { margin: 0 0 1.75rem; }
            figure img { display: block; border: 1px solid #ccc; }
            figure img.print { display: none; }
            figcaption { margin-top: .35rem; }
            figcaption .snapshot-name { font-weight: 600; }
            code, pre { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: .92em; }
            pre { background: #f4f4f4; padding: .6rem .8rem; overflow-x: auto; white-space: pre-wrap; }
            a { color: #0645ad; overflow-wrap: anywhere; }
            @media print {
              body { max-width: none; padding: 0; font-size: 11pt; color: #000; }
              a { color: #000; }
              h2 { break-after: avoid; }
              figure, pre, li { break-inside: avoid; }
              figure img { max-height: 16cm; width: auto; }
              figure img.screen { display: none; }
              figure img.print { display: block; }
            }
            """;

    private PageStyle() {
    }
}
