"""Watching runs in the browser with Drake's Meshcat: live, replayed, and as one HTML file.

One job per module:

- :mod:`~fst_drake.viewer.options`: the ``--view``/``--host``/``--port`` options (no Drake import);
- :mod:`~fst_drake.viewer.server`: start Meshcat (localhost by default) and keep it serving;
- :mod:`~fst_drake.viewer.car_overlay`: the links, coilovers, ARBs, tire force arrows and CG,
  which are not plant bodies, placed each frame;
- :mod:`~fst_drake.viewer.colors`: the viewer's colours and the link-force colour scale;
- :mod:`~fst_drake.viewer.layout`: draws the event's layout on the ground (``Event.layout``: the
  event's own geometry, the same the simulation uses);
- :mod:`~fst_drake.viewer.trail`: the CG's trail;
- :mod:`~fst_drake.viewer.replay`: a run folder recorded as a Meshcat animation;
- :mod:`~fst_drake.viewer.html_export`: that animation as one self-contained HTML page;
- :mod:`~fst_drake.viewer.live`: ``fst-drake run --view``.

Runs are read with :class:`fst_drake.events.run_folder.RunFolder`. Kept free of imports so that the command line can read :mod:`options` without loading Drake.
"""
