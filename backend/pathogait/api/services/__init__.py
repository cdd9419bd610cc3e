"""What the routes stand on: worker processes (:mod:`.pool`) running :mod:`.worker`'s functions, the result cache
(:mod:`.cache`) and the dispatch of a request through both (:mod:`.dispatch`)."""
