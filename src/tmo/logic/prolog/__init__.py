"""The SWI-Prolog backend (imported on demand: it needs SWI-Prolog and pyswip)."""
