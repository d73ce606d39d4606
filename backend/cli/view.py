"""`dd-designer view SCENARIO` (live) or `dd-designer view --replay TRACE`: the 3D view in viser.

Exit 2 when the scenario, one of its models or the trace cannot be used; otherwise it serves
until interrupted.
"""

import sys

from sim.document import ScenarioError
from sim.scenario import scenario_path


def register(subparsers) -> None:
    p = subparsers.add_parser("view", help="watch a scenario live, or replay a trace, in a 3D view (viser)")
    p.add_argument("scenario", nargs="?", help="a scenario file, or the name of a shipped one")
    p.add_argument("--replay", metavar="TRACE", help="play a trace file (.npz) instead of simulating")
    p.add_argument("--controller", choices=["python", "cpp"], help="controller target for every team")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8080, help="port to listen on (default 8080)")
    p.set_defaults(func=run)


def run(args) -> int:
    if (args.scenario is None) == (args.replay is None):
        print("dd-designer view: give either SCENARIO or --replay TRACE", file=sys.stderr)
        return 2
    import viser

    from sim.view import LiveView, ReplayView, live_engine, serve

    try:
        make_engine = live_engine(scenario_path(args.scenario), args.controller) if args.scenario else None
    except ScenarioError as error:
        print(error, file=sys.stderr)
        return 2
    if args.replay:
        try:
            from sim.trace import read_trace

            read_trace(args.replay)
        except (OSError, ValueError, KeyError) as error:
            print(f"{args.replay}: not a readable trace file ({error})", file=sys.stderr)
            return 2
    server = viser.ViserServer(host=args.host, port=args.port)
    try:
        view = ReplayView(server, args.replay) if make_engine is None else LiveView(server, make_engine)
        serve(view)
    finally:
        server.stop()
    return 0
