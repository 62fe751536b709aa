"""World database stage: connect to a database by SQLAlchemy URL and load a scenario's world."""
