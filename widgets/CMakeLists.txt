# widgets/: reusable Qt6 widgets (viewport, layers, panels). Filled in by the GUI work.
