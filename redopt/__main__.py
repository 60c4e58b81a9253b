from redopt.entry import main

main()
