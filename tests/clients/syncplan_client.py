"""syncplan_client.py - a small Python client of the syncplan HTTP API; problems as exceptions.

    from syncplan_client import Client, Problem
    client = Client("localhost:8080")          # http:// is added when no scheme is given
    plan = client.plan(request)                # the answer as a dict (JSON)
    rows = client.csv("sweep", request)        # the CSV answer as a list of rows (lists of str)
    try:
        client.plan({"inertia": {}})
    except Problem as p:                       # 4xx/5xx: the RFC 9457 problem document
        print(p.status, p.title, p.pointers)   # ['/inertia/sleeve', ...]

Every endpoint of api/README.md is a method: plan, pareto, sweep, batch, inverse, tolerance, each
taking the request as a dict and answering a dict. Needs python3-requests (Debian)."""
import csv
import io

import requests

ENDPOINTS = ("plan", "pareto", "sweep", "batch", "inverse", "tolerance")


class Problem(Exception):
    """A refused request: the server's problem document (RFC 9457).

    status, type, title and detail are the document's members; errors is its list of
    {"pointer", "detail"} (empty when it has none); pointers are the JSON Pointers alone, into
    the request that was sent; document is the whole document as a dict."""

    def __init__(self, document):
        self.document = document
        self.status = document.get("status")
        self.type = document.get("type")
        self.title = document.get("title", "")
        self.detail = document.get("detail", "")
        self.errors = document.get("errors", [])
        self.pointers = [e.get("pointer") for e in self.errors]
        lines = ["%s %s: %s" % (self.status, self.title, self.detail)]
        lines += ["  %s: %s" % (e.get("pointer"), e.get("detail")) for e in self.errors]
        super().__init__("\n".join(lines))


def base_url(url):
    """url with http:// in front when it names no scheme, and without a trailing slash."""
    url = url.strip()
    if "://" not in url:
        url = "http://" + url
    return url.rstrip("/")


class Client:
    """The API at base (e.g. "localhost:8080" or "https://syncplan.example"), with an optional
    bearer token and a timeout in seconds for each request."""

    def __init__(self, base, token=None, timeout=60.0):
        self.base = base_url(base)
        self.timeout = timeout
        self.session = requests.Session()
        if token:
            self.session.headers["Authorization"] = "Bearer " + token

    def post(self, endpoint, request, accept="application/json"):
        """POSTs request (a dict) to /v1/ENDPOINT; the requests.Response when it answers 200.
        Raises Problem for a problem document, requests' exceptions for the transport."""
        if endpoint not in ENDPOINTS:
            raise ValueError("unknown endpoint %r (one of %s)" % (endpoint, ", ".join(ENDPOINTS)))
        r = self.session.post("%s/v1/%s" % (self.base, endpoint), json=request,
                              headers={"Accept": accept}, timeout=self.timeout)
        if r.status_code != 200:
            try:
                document = r.json()
            except ValueError:
                document = {"status": r.status_code, "title": r.reason, "detail": r.text[:200]}
            raise Problem(document)
        return r

    def json(self, endpoint, request):
        """The answer of /v1/ENDPOINT as a dict."""
        return self.post(endpoint, request).json()

    def csv(self, endpoint, request):
        """The CSV answer of /v1/ENDPOINT as rows, the header first (lists of strings)."""
        return list(csv.reader(io.StringIO(self.post(endpoint, request, "text/csv").text)))

    def svg(self, endpoint, request):
        """The SVG figure of /v1/ENDPOINT's answer, as text."""
        return self.post(endpoint, request, "image/svg+xml").text


def _endpoint_method(name):
    def method(self, request):
        return self.json(name, request)
    method.__name__ = name
    method.__doc__ = "The answer of POST /v1/%s for request (a dict), as a dict; Problem when refused." % name
    return method


for _name in ENDPOINTS:
    setattr(Client, _name, _endpoint_method(_name))
