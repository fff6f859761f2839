"""What each training method is, in one registry; the trainers it names are in `learn.training`."""
