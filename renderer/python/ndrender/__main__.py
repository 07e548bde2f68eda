"""`python -m ndrender ARGS...`: the ndrender command (_cli.py)."""

from ._cli import main

if __name__ == "__main__":
    main()
