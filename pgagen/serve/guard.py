"""Serve stage, the HTTP guard: the outermost ASGI layer of the app (docs/design.md §9).

Before the app sees a request it checks, in this order, each with a one-line JSON error:

* the ``Host`` header against an allow-list (421): loopback names by default, so that a web
  page whose own name resolves to 127.0.0.1 (DNS rebinding) cannot reach a local server;
* the media type of a POST body (415): ``application/json`` (``application/toml`` where a
  route takes it), never the types a cross-site form or ``fetch`` may send without asking;
* the body size (413), declared or streamed.

Every response carries the security headers of :data:`SECURITY_HEADERS` and a
``Server-Timing`` header with the time the app spent on the request.
"""

from __future__ import annotations

import time

from pgagen.serve.jobs import Reply, error_reply

#: the names a local server answers to by default (any port)
LOOPBACK_HOSTS = ("localhost", "127.0.0.1", "::1")
#: an allow-list entry that lets every Host through (behind a proxy that checks it)
ANY_HOST = "*"
JSON_BODY = ("application/json",)

#: the pages load scripts, styles and data from this server only; no framing, no plugins
CONTENT_SECURITY_POLICY = "; ".join([
    "default-src 'self'",
    "script-src 'self'",             # the pages have no inline script or event handler
    "connect-src 'self' blob:",      # blob: the library zip the page itself made
    "style-src 'self'", "img-src 'self' data:", "object-src 'none'", "base-uri 'none'",
    "form-action 'none'", "frame-ancestors 'none'"])
SECURITY_HEADERS = (
    (b"content-security-policy", CONTENT_SECURITY_POLICY.encode()),
    (b"x-frame-options", b"DENY"),
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
    (b"cross-origin-resource-policy", b"same-origin"),
)


def host_name(header: str) -> str:
    """The name of a ``Host`` header without its port, lower case (``[::1]:8000`` -> ``::1``)."""
    h = header.strip().lower()
    if h.startswith("["):
        return h[1:h.index("]")] if "]" in h else h
    name, sep, port = h.rpartition(":")
    return name if sep and port.isdigit() and ":" not in name else h


def normal_hosts(names) -> frozenset[str]:
    """An allow-list as given (``--allow-host``: names, IP literals, ``[::1]``, ``*``)."""
    out = set()
    for n in names:
        n = n.strip().lower()
        out.add(n[1:-1] if n.startswith("[") and n.endswith("]") else n)
    return frozenset(out)


def served_hosts(bound: str, extra) -> tuple[str, ...]:
    """The allow-list of ``pgagen serve --host BOUND --allow-host NAME...``: the loopback
    names, the bound address unless it is a wildcard (0.0.0.0, ::), and the extra names."""
    own = () if bound in ("", "0.0.0.0", "::") else (bound,)
    return tuple(dict.fromkeys(LOOPBACK_HOSTS + own + tuple(extra)))


def media_type(value: str) -> str:
    """``application/json; charset=utf-8`` -> ``application/json``."""
    return value.split(";", 1)[0].strip().lower()


def _header(scope, name: bytes) -> str | None:
    for k, v in scope.get("headers", []):
        if k == name:
            return v.decode("latin-1")
    return None


def _shown(text: str) -> str:
    """Client text in a message: printable ASCII only, at most 80 characters."""
    clean = "".join(c if " " <= c <= "~" else "?" for c in text)
    return clean[:80] + ("..." if len(clean) > 80 else "")


class Guard:
    """The checks and headers above, around an ASGI app.  ``hosts``: the allow-list;
    ``body_types``: path -> media types its POST takes (others: :data:`JSON_BODY`)."""

    def __init__(self, app, max_bytes: int, hosts=LOOPBACK_HOSTS,
                 body_types: dict[str, tuple[str, ...]] | None = None):
        self.app, self.max_bytes = app, max_bytes
        self.hosts = normal_hosts(hosts)
        self.body_types = body_types or {}

    def refusal(self, scope) -> Reply | None:
        """The error for a request the guard turns away before the app sees it (None: pass)."""
        host = _header(scope, b"host")
        if ANY_HOST not in self.hosts and (host is None or host_name(host) not in self.hosts):
            shown = _shown(host or "")
            return error_reply(421, "bad_host", f"host '{shown}' is not served here; start "
                               f"pgagen serve with --allow-host {shown or 'NAME'} to allow it"
                               if host else "the request has no Host header")
        if scope["method"] == "POST":
            wanted = self.body_types.get(scope["path"], JSON_BODY)
            got = media_type(_header(scope, b"content-type") or "")
            if got not in wanted:
                return error_reply(415, "unsupported_media_type",
                                   f"a POST body must be {' or '.join(wanted)}, got "
                                   f"'{_shown(got) or 'none'}'")
        declared = _header(scope, b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.max_bytes:
            return self._too_large()
        return None

    def _too_large(self) -> Reply:
        return error_reply(413, "too_large", f"request body over {self.max_bytes // 1024} KiB")

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        refused = self.refusal(scope)
        if refused is not None:
            return await send_reply(send, refused)
        started = stopped = False
        seen = 0

        async def limited_receive():
            nonlocal seen, started, stopped
            msg = await receive()
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                if seen > self.max_bytes:     # answer 413 now; the app sees a disconnect
                    if not started:
                        started = stopped = True
                        await send_reply(send, self._too_large())
                    return {"type": "http.disconnect"}
            return msg

        async def guarded_send(msg):
            nonlocal started
            if stopped:
                return
            if msg["type"] == "http.response.start":
                started = True
                ms = (time.perf_counter() - t0) * 1000
                msg = dict(msg, headers=with_security_headers(msg.get("headers", [])) + [
                    (b"server-timing", f"app;dur={ms:.3f}".encode())])
            await send(msg)

        await self.app(scope, limited_receive, guarded_send)


def with_security_headers(headers) -> list:
    """The headers with each of :data:`SECURITY_HEADERS` the app did not set itself."""
    headers = list(headers)
    have = {k.lower() for k, _ in headers}
    return headers + [(k, v) for k, v in SECURITY_HEADERS if k not in have]


async def send_reply(send, r: Reply) -> None:
    """Send a whole reply on an ASGI ``send`` (with the security headers)."""
    await send({"type": "http.response.start", "status": r.status,
                "headers": with_security_headers([
                    (b"content-type", r.content_type.encode()),
                    (b"content-length", str(len(r.body)).encode())])})
    await send({"type": "http.response.body", "body": r.body})
