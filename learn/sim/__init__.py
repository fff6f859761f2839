"""The simulator and the dual-MDP environment: PyBullet, the hands, the adapted URDF, scripted demonstrations."""
