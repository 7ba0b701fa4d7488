"""``fst-drake view RUN_FOLDER``: replay a finished run in Meshcat, or save it as one HTML page.

Nothing is simulated: the replay poses the car from the run's ``states.npz``
(see :mod:`fst_drake.viewer`).
"""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser(
        "view",
        help="replay a run folder in the browser (Meshcat), or write it as one HTML file",
        description="Replay a finished run from its run folder (states.npz, vehicle/, scenario.yaml) without "
        "simulating it again. Serves Meshcat and prints its URL until Ctrl-C, or with --html writes "
        "a self-contained HTML replay that opens with no server, and exits.",
    )
    p.add_argument("run_folder", type=Path, help="a run folder made by fst-drake run")
    p.add_argument(
        "--html", type=Path, default=None, metavar="FILE", help="write a self-contained HTML replay to FILE and exit"
    )
    p.add_argument(
        "--fps",
        type=float,
        default=30.0,
        help="frames per second of the replay (default 30; fewer make a smaller HTML file)",
    )
    p.add_argument("--fixed-camera", action="store_true", help="keep the camera where the car starts")
    from fst_drake.viewer.options import add_server_arguments  # --host, --port (no Drake import)

    add_server_arguments(p)
    p.set_defaults(func=_view)


def _view(args) -> int:
    from fst_drake.errors import InputError
    from fst_drake.events.run_folder import RunFolder

    if not args.fps > 0:
        raise InputError("--fps", str(args.fps), "expected a positive number of frames per second")
    if args.html is not None:
        from fst_drake.output import check_writable
        from fst_drake.viewer.html_export import export_html

        check_writable(args.html, "--html")
        RunFolder(args.run_folder).require_car("replay")

        size, replay = export_html(args.run_folder, args.html, fps=args.fps, follow=not args.fixed_camera)
        print(f"wrote {args.html} ({size / 1e6:.1f} MB, {replay.plan.n_frames} frames at {replay.plan.fps:.0f} fps)")
        return 0

    from fst_drake.viewer.replay import record_replay
    from fst_drake.viewer.server import serve_until_interrupted, start_meshcat, web_url

    run = RunFolder(args.run_folder)
    run.require_car("replay")
    meshcat = start_meshcat(args.host, args.port, quiet=True)  # the URL is printed below
    replay = record_replay(meshcat, run, fps=args.fps, follow=not args.fixed_camera)
    print(
        f"replay of {args.run_folder} ({replay.plan.n_frames} frames at {replay.plan.fps:.0f} fps): "
        f"{web_url(meshcat, args.host)}",
        flush=True,
    )
    serve_until_interrupted(meshcat)
    return 0
