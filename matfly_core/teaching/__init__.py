"""Teaching with the book: the student edition, grading a student's notebook, the website.

* :mod:`.notebooks` - the chapters' nbgrader cells (answer cells, check cells, points) and
  running a notebook in a fresh kernel (test mode or full);
* :mod:`.student` - the student edition, built with nbgrader's own preprocessors;
* :mod:`.grading` - run a notebook, score every check cell by nbgrader's rule, a table and
  ``<name>.grade.json``;
* :mod:`.site` - the executed book as a static website (Sphinx, myst-nb, sphinx-book-theme);
* :mod:`.cli` - ``python -m matfly_core student | grade | site``.
"""
