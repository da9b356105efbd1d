"""Serve stage, the connection deadlines of ``pgagen serve`` on uvicorn (docs/design.md §9).

uvicorn closes a connection that stays idle between requests (``timeout_keep_alive``), but a
client that sends half a request line or half a body and then stalls holds its connection
forever.  :func:`read_deadline_protocol` gives uvicorn's h11 protocol a read deadline: a
request must arrive whole within ``seconds`` of its first byte (or of the connection's
opening); otherwise the server answers 408, if it has not started a response, and closes
the connection.  The deadline is absolute, so a client trickling one byte at a time is
closed as surely as a silent one; a request that has arrived runs under the job budgets.
"""

from __future__ import annotations

import json

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

#: the client's h11 states while its request is still arriving
READING = (h11.IDLE, h11.SEND_BODY)


def timeout_response() -> bytes:
    """The raw 408 answer (the request never reached the app, so no h11 response exists)."""
    body = json.dumps({"error": {"code": "request_timeout", "message": "the request did not "
                                 "arrive in time; the connection is closed", "column": None}})
    return (f"HTTP/1.1 408 Request Timeout\r\ncontent-type: application/json\r\n"
            f"content-length: {len(body)}\r\nconnection: close\r\n"
            f"x-content-type-options: nosniff\r\n\r\n{body}").encode()


class ReadDeadlineProtocol(H11Protocol):
    """uvicorn's h11 protocol with the read deadline of the module docstring."""

    read_timeout: float = 10.0

    def connection_made(self, transport) -> None:  # type: ignore[override]
        """Open: the first request's deadline starts now."""
        super().connection_made(transport)
        self.read_timer = None
        self._arm()

    def data_received(self, data: bytes) -> None:
        """Bytes of a new request start its deadline; a request complete stops it."""
        if self.read_timer is None and self.conn.their_state in READING:
            self._arm()
        super().data_received(data)
        self._settle()

    def on_response_complete(self) -> None:
        """A pipelined request already buffered starts its deadline at once."""
        super().on_response_complete()
        if self.conn.their_state is h11.SEND_BODY or (
                self.conn.their_state is h11.IDLE and self.conn.trailing_data[0]):
            self._arm()

    def connection_lost(self, exc) -> None:
        """Closed: no deadline left to keep."""
        self._disarm()
        super().connection_lost(exc)

    def _arm(self) -> None:
        if self.read_timer is None:
            self.read_timer = self.loop.call_later(self.read_timeout, self._expired)

    def _disarm(self) -> None:
        if getattr(self, "read_timer", None) is not None:
            self.read_timer.cancel()
            self.read_timer = None

    def _settle(self) -> None:
        if self.conn.their_state not in READING or self.transport.is_closing():
            self._disarm()

    def _expired(self) -> None:
        self.read_timer = None
        if self.transport.is_closing() or self.conn.their_state not in READING:
            return
        if self.cycle is None or not self.cycle.response_started:
            self.transport.write(timeout_response())
        self.transport.close()


def read_deadline_protocol(seconds: float) -> type[ReadDeadlineProtocol]:
    """The protocol class to hand uvicorn (``http=``) for a read deadline of ``seconds``."""
    return type("ReadDeadlineProtocol", (ReadDeadlineProtocol,), {"read_timeout": seconds})
