"""Words the plot scripts of tools/ put on figures, in one place: a seed count that says
"1 seed", not "1 seeds", and a spread that is only called mean ± std when there are seeds to
spread over."""


def seeds_label(n):
    """'1 seed' or 'N seeds'."""
    return f"{n} seed" if n == 1 else f"{n} seeds"


def spread_label(n):
    """What a band around a curve of n seeds shows."""
    return "one seed, no spread" if n == 1 else f"mean ± std over {seeds_label(n)}"
