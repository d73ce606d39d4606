"""Monitoring: live runs (a simulation job, a simulation started from the command line, a robot
program) fanned out to dashboard clients over websockets.

- `frames.py`: the wire format of a monitoring stream, in and out (documented there).
- `hub.py`: `RunHub`, the live runs, and `Subscriber`, one client's bounded queue (back-pressure).
- `source.py`: `MonitorSource`, a small blocking client that pushes a stream to `/ws/ingest/{name}`.
- `tcp.py`: the TCP ingest port for the generated C++ robot program's monitoring stream.
- `transport.py`: the uvicorn websocket protocol the service should run with (bounded send buffer,
  no compression on monitoring paths).
"""
