"""The event-driven dispatch simulator (the CMDP of thesis §3.1): riders move on realised travel times."""
