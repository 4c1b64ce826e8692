#!/usr/bin/python3
"""examples.py - runs every `$ command` transcript of both READMEs; checks its output byte for byte.

Usage: examples.py path/to/syncplan [FILE.md ...]   (make docs-check; the files default to both)
A transcript is a fenced block whose lines begin with "$ "; the lines up to the next "$ " or the
fence are the command's expected standard output, byte for byte. Commands run in bash from the
repository's top with ./build/syncplan replaced by the binary under test; each block that calls
localhost:8080 gets a fresh `syncplan serve --port 0` (its port put in place of 8080), so that
counters in /metrics start from zero. A block after a line `<!-- not run: REASON -->` is skipped."""
import os
import re
import subprocess
import sys

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def transcripts(path):
    """(line number, [(command, expected output)]) for each transcript block of the file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    blocks, i, skip = [], 0, False
    while i < len(lines):
        if lines[i].startswith("<!-- not run:"):
            skip = True
        if lines[i].startswith("```"):
            start, i = i + 1, i + 1
            body = []
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            if body and body[0].startswith("$ ") and not skip:
                pairs = []
                for ln in body:
                    if ln.startswith("$ "):
                        pairs.append([ln[2:], []])
                    else:
                        pairs[-1][1].append(ln)
                blocks.append((start, [(c, "\n".join(o) + "\n" if o else "") for c, o in pairs]))
            skip = False
        i += 1
    return blocks


def start_server(binary):
    """A fresh server on a free loopback port: (process, port)."""
    p = subprocess.Popen([binary, "serve", "--port", "0", "--log-level", "error"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = p.stdout.readline()
    m = re.search(r":(\d+)$", line.strip())
    if not m:
        p.kill()
        sys.exit("docs: the server did not start: %r" % line)
    return p, int(m.group(1))


def stop_server(p):
    p.terminate()
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()


POST = re.compile(r"^curl -s '?127\.0\.0\.1:\d+/v1/(\w+)(?:\?format=(\w+))?'? [^|]*?-d @(\S+)")


def same_as_solve(binary, command, port):
    """For a POST of a request file: None when `syncplan solve` prints the server's body byte for
    byte, else what differs."""
    m = POST.match(command)
    if port is None or not m:
        return None
    curl = command.split(" | ", 1)[0]
    served = subprocess.run(["bash", "-c", curl], cwd=TOP, capture_output=True, timeout=120).stdout
    fmt = m.group(2) or ("csv" if "Accept: text/csv" in curl else "svg" if "Accept: image/svg" in curl else "json")
    solved = subprocess.run([binary, "solve", "--format", fmt, m.group(1), m.group(3)],
                            cwd=TOP, capture_output=True, timeout=120).stdout
    SAME_AS_SOLVE.append(m.group(1))
    if served != solved or not served:
        return "syncplan solve %s %s differs from the server's %d bytes (%d bytes)" % (
            m.group(1), m.group(3), len(served), len(solved))
    return None


SAME_AS_SOLVE = []


def run_block(binary, path, start, pairs):
    """Failures of one block, as messages (empty when every output matched)."""
    server, port = (None, None)
    if any("localhost:8080" in c or "127.0.0.1:8080" in c for c, _ in pairs):
        server, port = start_server(binary)
    failures, posts = [], []
    try:
        for command, want in pairs:
            run = command.replace("./build/syncplan", binary)
            if port is not None:
                run = run.replace("localhost:8080", "127.0.0.1:%d" % port).replace("127.0.0.1:8080", "127.0.0.1:%d" % port)
            r = subprocess.run(["bash", "-o", "pipefail", "-c", run], cwd=TOP, capture_output=True, text=True,
                               timeout=120)
            got = r.stdout
            if port is not None:
                got = got.replace("127.0.0.1:%d" % port, "127.0.0.1:8080")
            got = got.replace("\r\n", "\n")
            if got != want:
                failures.append("%s:%d: $ %s\n  expected: %r\n  got:      %r" % (
                    os.path.relpath(path, TOP), start, command[:120], want[:400], got[:400]))
            posts.append((command, run))
        # after the transcript, so that the repeated POSTs leave its /metrics alone
        for command, run in posts:
            same = same_as_solve(binary, run, port)
            if same:
                failures.append("%s:%d: $ %s\n  %s" % (os.path.relpath(path, TOP), start, command[:120], same))
    finally:
        if server is not None:
            stop_server(server)
    return failures


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("\n\n")[1])
    binary = os.path.abspath(sys.argv[1])
    files = sys.argv[2:] or [os.path.join(TOP, "README.md"), os.path.join(TOP, "api", "README.md")]
    failures, commands = [], 0
    for path in files:
        for start, pairs in transcripts(path):
            commands += len(pairs)
            failures += run_block(binary, path, start, pairs)
        print("docs: %s: %d transcript commands" % (os.path.relpath(path, TOP),
                                                    sum(len(p) for _, p in transcripts(path))))
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    print("docs: %d commands run; %d POSTs of a request file answered alike by syncplan solve (%s); "
          "%d differ" % (commands, len(SAME_AS_SOLVE), " ".join(sorted(set(SAME_AS_SOLVE))), len(failures)))
    sys.exit(1 if failures or commands == 0 else 0)


if __name__ == "__main__":
    main()
