"""Small domains that show the library on something other than the kitchen."""
