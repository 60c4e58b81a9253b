from redopt.cli import main

main()
