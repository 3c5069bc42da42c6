"""The web console: watch the transparent matrix and steer the robot from a browser."""
