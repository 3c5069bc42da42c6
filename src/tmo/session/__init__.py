"""Sessions: a robot working through a meal while a person steers it with directives."""
