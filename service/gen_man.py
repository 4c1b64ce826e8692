#!/usr/bin/python3
"""gen_man.py - writes syncplan.1 (man(7) roff) from the program's own --help texts.

Usage: gen_man.py path/to/syncplan > syncplan.1  (make install runs it; nothing is written by hand,
so the page says what --help says)."""
import re
import subprocess
import sys


def helptext(binary, *args):
    """The text `syncplan ARGS --help` prints; exits with its reason when the program fails."""
    r = subprocess.run([binary, *args, "--help"], capture_output=True, text=True, check=False)
    if r.returncode != 0 or not r.stdout:
        sys.exit("gen_man.py: %s %s --help failed: %s" % (binary, " ".join(args), r.stderr))
    return r.stdout


def roff(text):
    """Text escaped for roff: backslashes, and a leading dot or quote that would read as a request."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\n".join(("\\&" + ln) if ln[:1] in (".", "'") else ln for ln in text.split("\n"))


FLAG = re.compile(r"^  (--[a-z-]+) +(SYNCPLAN_[A-Z_]+) +(.*)$")


def flags_section(serve_help):
    """serve's flag table as .TP entries, and the prose before it as paragraphs."""
    prose, flags = [], []
    for line in serve_help.rstrip("\n").split("\n")[1:]:
        m = FLAG.match(line)
        if m:
            flags.append(".TP\n.BR %s \" \" \\fIVALUE\\fR\n%s\n(environment: \\fB%s\\fR)"
                         % (roff(m.group(1)), roff(m.group(3)), m.group(2)))
        else:
            prose.append(line)
    return ".nf\n%s\n.fi\n%s" % (roff("\n".join(prose).strip("\n")), "\n".join(flags))


def main():
    binary = sys.argv[1]
    top = helptext(binary)
    version = subprocess.run([binary, "--version"], capture_output=True, text=True,
                             check=True).stdout.split()[-1]
    usage = top.split("usage:\n", 1)[1].split("\n\n", 1)[0]
    synopsis = [ln.strip() for ln in usage.split("\n") if ln.startswith("  syncplan")]
    out = [
        '.TH SYNCPLAN 1 "" "syncplan %s" "User Commands"' % version,
        ".nh\n.ad l",
        ".SH NAME",
        "syncplan \\- " + roff(top.split("\n", 1)[0].split(" - ", 1)[1]),
        ".SH SYNOPSIS",
        "\n.br\n".join(".B " + roff(s) for s in synopsis),
        ".SH DESCRIPTION",
        ".nf\n%s\n.fi" % roff(top.split("\n\n", 1)[1].rstrip("\n")),
        ".SH SERVE",
        flags_section(helptext(binary, "serve")),
    ]
    for command in ("solve", "health"):
        out += [".SH " + command.upper(), ".nf\n%s\n.fi" % roff(helptext(binary, command).rstrip("\n"))]
    out += [
        ".SH EXIT STATUS",
        "0 on success; 1 when a request is refused (solve) or the server is unhealthy (health);"
        " 2 on bad usage, I/O or a bad SYNCPLAN_* value.",
        ".SH SEE ALSO",
        "The API reference: GET /openapi.yaml of a running server, and api/README.md of the source.",
        ".SH LICENSE",
        "MIT; copyright the syncplan authors.",
    ]
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
