"""Language: directives to overlays, goals, removals and corrections; rules and traces to English."""
