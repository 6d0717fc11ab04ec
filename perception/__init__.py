"""The robot's eyes: camera image in, plain dataclasses out (numpy and OpenCV only)."""
