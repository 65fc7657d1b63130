"""Pieces every HTML page of the report room shares: one self-contained file with inline CSS,
images as data: URIs, and a content security policy that forbids loading anything else."""

from __future__ import annotations

import base64
from html import escape
from typing import Any

CONTENT_SECURITY_POLICY = "default-src 'none'; img-src data:; style-src 'unsafe-inline'"
"""The page may load nothing from outside itself."""

STYLE = """
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 0 auto; max-width: 1000px;
       padding: 1em 1.5em; color: #222; background: #fff; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.55em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; }
.verdict { padding: 0.7em 1em; border-radius: 6px; font-size: 1.2em; margin: 0.6em 0; }
.pass { background: #dff3df; border: 2px solid #3c9a3c; }
.fail { background: #fbe0dc; border: 2px solid #c0392b; }
.unassessed { background: #ececec; border: 2px solid #7a7a7a; }
.incomplete { background: #fff3cd; border: 2px solid #d4a017; padding: 0.5em 1em;
              border-radius: 6px; }
.sev-advice { color: #2f6fb0; } .sev-minor { color: #a86a00; }
.sev-serious { color: #c0392b; font-weight: bold; }
.sev-dangerous { color: #8e1f8e; font-weight: bold; }
.mark-red { background: #f8d0cc; } .mark-yellow { background: #fbf0c0; }
.mark-blue { background: #d3e3f8; }
.cell-hit { font-weight: bold; background: #fde9e4; }
img.figure { max-width: 100%; height: auto; display: block; margin: 0.4em 0; }
img.picture, img.spot { max-width: 240px; height: auto; cursor: zoom-in; }
img.spot { max-width: 160px; }
img.picture:focus, img.spot:focus { position: fixed; inset: 2vh 2vw; max-width: 96vw;
                    max-height: 96vh; width: auto; margin: auto; z-index: 10;
                    cursor: zoom-out; box-shadow: 0 0 0 100vmax rgba(0, 0, 0, 0.75);
                    outline: none; }
.legend span { display: inline-block; width: 0.9em; height: 0.9em; border-radius: 50%;
               margin: 0 0.3em 0 0.9em; vertical-align: middle; }
.legend .advice { background: #4a90d9; } .legend .minor { background: #e8a33d; }
.legend .serious { background: #d9472b; } .legend .dangerous { background: #8e1f8e; }
p.meta { color: #555; margin-top: 0; }
footer { margin-top: 2em; color: #777; font-size: 0.8em; }
"""


def data_uri(png: bytes) -> str:
    """A PNG as a data: URI."""
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def image(png: bytes, alt: str, css_class: str = "figure", enlarge: bool = False) -> str:
    """An inline <img> of a PNG; `enlarge`: a click shows it full size over the page (CSS
    only, the page runs no script); a click beside it brings it back."""
    focus = ' tabindex="0" title="click to enlarge"' if enlarge else ""
    return f'<img class="{css_class}" src="{data_uri(png)}" alt="{escape(alt)}"{focus}>'


def table(headers: list[str], rows: list[list[Any]], row_attrs: list[str] | None = None) -> str:
    """An HTML table (no header row when `headers` are all empty); cells are HTML already
    (escape text before)."""
    head = "".join(f"<th>{h}</th>" for h in headers)
    thead = f"<thead><tr>{head}</tr></thead>" if head else ""
    body = []
    for i, row in enumerate(rows):
        attrs = f" {row_attrs[i]}" if row_attrs else ""
        body.append(f"<tr{attrs}>" + "".join(f"<td>{cell}</td>" for cell in row) + "</tr>")
    return f"<table>{thead}<tbody>{''.join(body)}</tbody></table>"


def page(title: str, body: str) -> str:
    """A whole HTML document around `body`."""
    return (
        "<!DOCTYPE html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        f'<meta http-equiv="Content-Security-Policy" content="{CONTENT_SECURITY_POLICY}">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{escape(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
        f"{body}\n</body>\n</html>\n"
    )
