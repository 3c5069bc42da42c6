"""Speech: the robot's say steps and replies spoken with espeak-ng (tmo.voice.speak)."""
