"""uvicorn's websocket protocol with a bounded kernel send buffer.

Back-pressure reaches the run hub only once everything below it is full: the kernel's socket
send buffer, which Linux autotunes up to `net.ipv4.tcp_wmem` (4 MB by default), would hold
seconds of a 50 Hz stream for a slow client, stale when it finally arrives. Websocket
connections made with this protocol get a send buffer of SEND_BUFFER bytes instead (the kernel
doubles it), so a slow monitoring client starts losing its oldest frames after a fraction of a
second. Plain HTTP connections (downloads) keep the autotuned buffer: the upgrade to a websocket
is what calls `connection_made` here.

    uvicorn.run(app, ws=BoundedSendBufferProtocol)   # or uvicorn.Config(app, ws=...)
"""

from __future__ import annotations

import logging
import socket

from uvicorn.protocols.websockets.websockets_sansio_impl import WebSocketsSansIOProtocol

SEND_BUFFER = 32 * 1024

logger = logging.getLogger(__name__)


class BoundedSendBufferProtocol(WebSocketsSansIOProtocol):
    def connection_made(self, transport) -> None:
        sock = transport.get_extra_info("socket")
        if sock is not None:
            try:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, SEND_BUFFER)
            except OSError as exc:  # not fatal: the hub still bounds its own queue
                logger.debug("could not bound the send buffer: %s", exc)
        super().connection_made(transport)
