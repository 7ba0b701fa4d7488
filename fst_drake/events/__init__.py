"""The events and their runner.

- :mod:`~fst_drake.events.base`: the event contract (what every event provides);
- :mod:`~fst_drake.events.registry`: the events by name (a module here with an ``EVENT``);
- the events, one module each: ``static``, ``acceleration``, ``braking``, ``skidpad``,
  ``constant_radius``, ``step_steer`` (and any other module with an ``EVENT``);
- :mod:`~fst_drake.events.scenario`: scenario files into dataclasses (the shared settings plus the
  event's section);
- :mod:`~fst_drake.events.runner`: the simulation loop, the channels, the command's time split;
- :mod:`~fst_drake.events.run_folder`: the run folder, written and read;
- helpers the events share: ``common`` (the driver they build, a straight lane), ``initial`` (the
  settled start), ``timing`` (line crossings, step response, understeer fit), ``footprint`` (the
  car's outline and contact patches against cones), ``channels``, ``plots``, ``plot_worker``.

How to add an event: ``docs/adding-an-event.md``.
"""
