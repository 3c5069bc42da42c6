"""Sessions: a robot working through a task while a person steers it with directives."""
