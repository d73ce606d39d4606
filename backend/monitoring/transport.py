"""uvicorn's websocket protocol, tuned for monitoring streams. Run the service with it:

    uvicorn.run(app, ws=MonitoringProtocol)   # or uvicorn.Config(app, ws=MonitoringProtocol)

Two changes to uvicorn's sans-I/O websockets protocol:

- A bounded kernel send buffer. Back-pressure reaches the run hub only once everything below it
  is full: the socket send buffer, which Linux autotunes up to `net.ipv4.tcp_wmem` (4 MB by
  default), would hold seconds of a 50 Hz stream for a slow client, stale when it finally
  arrives. Websocket connections get SEND_BUFFER bytes instead (the kernel doubles it), so a slow
  monitoring client starts losing its oldest frames within a fraction of a second. Plain HTTP
  (downloads) keeps the autotuned buffer: connection_made here runs at the websocket upgrade.
- No permessage-deflate on the monitoring paths (/ws/runs/, /ws/ingest/): compressing every
  batch once per client costs more CPU than the whole fan-out (10 clients x 35 KB x 50 Hz is
  17 MB/s through zlib), and the clients are on the LAN. Live validation keeps compression.
"""

from __future__ import annotations

import logging
import socket

from uvicorn.protocols.websockets.websockets_sansio_impl import WebSocketsSansIOProtocol

SEND_BUFFER = 32 * 1024
UNCOMPRESSED_PATHS = ("/ws/runs/", "/ws/ingest/")

logger = logging.getLogger(__name__)


class MonitoringProtocol(WebSocketsSansIOProtocol):
    def connection_made(self, transport) -> None:
        sock = transport.get_extra_info("socket")
        if sock is not None:
            try:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, SEND_BUFFER)
            except OSError as exc:  # not fatal: the hub still bounds its own queue
                logger.debug("could not bound the send buffer: %s", exc)
        super().connection_made(transport)

    def handle_connect(self, event) -> None:
        if event.path.startswith(UNCOMPRESSED_PATHS):
            self.conn.available_extensions = []
        super().handle_connect(event)
