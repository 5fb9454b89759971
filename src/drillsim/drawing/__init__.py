"""Drawing: figures from numbers, below every result type, analysis, the gallery and the report.

Each function draws on a :class:`matplotlib.figure.Figure` of its own (never the global
pyplot state) and returns it; it reads the numbers it is given and computes nothing of
the model, so the result types (their ``plot()``), the analyses, the gallery
(:mod:`drillsim.figures`) and the report (:mod:`drillsim.advise.report`) all draw
through it:

- :mod:`~drillsim.drawing.style`: the one style (a figure, its axes, font sizes, the
  stick bands, ticks, legends placed in empty space);
- :mod:`~drillsim.drawing.notation`: the paper's symbols as labels, in TeX and HTML;
- :mod:`~drillsim.drawing.time_series`: a run's time series (any result of
  :class:`drillsim.protocol.Run`);
- :mod:`~drillsim.drawing.results`: the ``plot()`` of the other result types (limit
  cycles, roots, orbits, branches, hysteresis, sticks, the friction law);
- :mod:`~drillsim.drawing.diagram`: the bifurcation diagram from its numbers;
- :mod:`~drillsim.drawing.operating_map`: an operating map and its safe windows.
"""
